# Paper Fig. 9a: an adobe wall fixed to the ground, struck by a wrecking ball (a 511 kg
# steel sphere, a dynamic rigid body thrown at 6 m/s): it cracks around the ball and
# comes down. The mesh starts near the paper's size (paper: 338 nodes, 1109 elements;
# here mesh_size 0.15 gives 422 nodes, 1253 elements). The run lasts 4 s at 30 frames
# per second (real time), until the debris lies still (3 s until 2026-12-25: below).
#
# Table 1's wall #1 row, unchanged: lambda 6.03e8, mu 1.21e8, phi 3015, psi 6030,
# rho 2309, tau 6030 (with 0.15 m elements a strength of about 6030 / 0.15^2 = 270 kPa,
# adobe-like; docs/toughness.md).
# Departures from the paper, each measured (the runs: docs/scenes.md, "wall"):
# - snapping scaled to the coarse mesh (snap_distance 0.05 m, paper 5 mm; snap_angle
#   0.3 rad, paper 0.1; min_volume_fraction 0.3): 5 mm is a thirtieth of an element
#   here. With the paper's snapping (2026-12-18) the mesh grew from 1253 to 12,744
#   elements by 13.3 ms (the paper's wall ended at 8,275), mass scaling's 1% budget ran
#   out at 9.0 ms and the step fell to 0.02 of the first; again on 2026-12-24 (a copy
#   without the three keys, `nice -n 10 fracture --threads 1 run COPY --no-render`):
#   13,012 steps for the first 16.6 ms, a mean step of 0.07 of the first, stopped there;
# - `rolling_resistance: 0.3` on the ball (collide/obstacle_contact.hpp, docs/contact.md):
#   without it the ball was 5.56 m out and still rolling at 3 s;
# - the default restitution 0.3 on the floor and between pieces (collide/restitution.hpp):
#   a 2 s copy without it (2026-12-23) still had 22.7% of its peak kinetic energy,
#   pieces hopping 1.6 m high;
# - the viscous stress integrated implicitly (`method: imex`, docs/integrators.md): with
#   symplectic Euler Table 1's psi 6030 holds the step at 3.5e-6 s, against 1.8e-5 s.
# The ball meets the wall by overlap volume (`method: overlap_volume`, docs/contact.md
# "Sphere by overlap volume"), as the paper's meshes meet each other, since
# 2026-12-24; before, by the node test, whose force is not its energy's gradient: a
# copy with a 2% shorter step rose 1,850 J (9.8% of the energy scale) between two
# frames, which by overlap volume falls at every frame (README Known limits).
# Measured (2026-12-25, after friction's stick cap came to be shared over the patches at
# a node, docs/contact.md "Friction"; it changes every run with friction; `python3
# bench/scene_benchmark.py ... --no-render --keep DIR --jobs 1 --threads 1`, one scene
# at a time beside the glass's run, load 2; the frames drawn afterwards from its PLYs by
# `fracture render`, the README sheet): 329,791 steps (328,183 before), 11.9 min; 86
# fragments, 15 over 1% of the wall (28.3, 12.4, 8.0, 7.5, 5.7%, ...; 89 and 16 before),
# 1253 -> 1938 elements, 422 -> 1608 nodes (the paper's wall ended at 6892 / 8275: this
# scene's wider snapping grows the mesh less), 17.2 m^2 of crack surface; the ball at
# rest among the debris from 0.87 s, its centre at y = 0.87 m; kinetic energy under 1%
# of its 3957 J peak from 3.0 s, 0.099% at 4 s (0.21% before); total energy 21,100 ->
# 5,498 J, falling at every frame; 2.16 conjugate-gradient iterations a step (2.27).
# Frames: the wall bursts around the ball, slabs fall to its right, a stub stands at
# its left end on the fixed base; the debris lies still from 3 s. Profile
# (shares of the stage time): fragment contact 57% (narrow phase 55%), viscous solve
# 16%, ground 13%, fracture test 6%, the ball 3%. Against wall_heavy.yaml
# (bench/scene_checks.py): wall_heavy ends in more fragments (144 against 86) and more
# crack surface (20.4 against 17.2 m^2).
# Earlier runs and settings: docs/scenes.md, "wall".
name: wall
duration: 4.0
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity at the elastic step: docs/integrators.md
  time_step: auto
materials:
  adobe:
    lambda: 6.03e8
    mu: 1.21e8
    phi: 3015
    psi: 6030
    density: 2309
    toughness: 6030
fracture:
  snap_distance: 0.05
  snap_angle: 0.3
  min_volume_fraction: 0.3
bodies:
  - name: wall
    shape: {type: box, size: [2.0, 0.25, 1.2]}
    mesh_size: 0.15
    material: adobe
    position: [0, 0, 0.6]
    fixed:
      - below: {normal: [0, 0, 1], offset: 0.01}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
  - type: sphere
    name: ball
    radius: 0.25
    method: overlap_volume    # the elements' overlap with the ball, as the paper's tets (header)
    motion: dynamic
    density: 7800          # 511 kg
    position: [0.2, -0.4, 0.75]
    velocity: [0, 6, 0]
    rolling_resistance: 0.3   # not in the paper: stops the ball rolling (header)
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [2.2, -3.4, 1.6], look_at: [0, 0, 0.55], up: [0, 0, 1], fov_deg: 40}
