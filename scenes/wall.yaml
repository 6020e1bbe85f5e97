# Paper Fig. 9a: an adobe wall fixed to the ground, struck by a wrecking ball (a 511 kg
# steel sphere, a dynamic rigid body thrown at 6 m/s): it cracks around the ball and
# comes down. The mesh starts near the paper's size (paper: 338 nodes, 1109 elements;
# here mesh_size 0.15 gives 422 nodes, 1253 elements). The run lasts 3 s at 30 frames
# per second (real time), until the debris lies still.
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
# Measured (2026-12-24, ball by overlap volume, `nice -n 5 fracture --threads 1 run
# scenes/wall.yaml --profile --checkpoint-every 6`, rendered, beside wall_heavy's run,
# load 2: 9.8 min of wall time, the profile's total 589 s): 307,812 steps, step 1.56e-5 s
# at the start and 9.74e-6 s at the smallest (0.63), no mass added; 105 fragments, 28 over
# 1% of the wall (11.1, 8.2, 5.6, 5.4, 4.9%, ...), 1253 -> 1976 elements, 422 -> 1746 nodes
# (the paper's wall ended at 6892 / 8275: this scene's wider snapping grows the mesh
# less), 18.9 m^2 of crack surface; the ball stops against the fixed base at about 2.1 s,
# its centre at y = 0.56 m (the wall's face at 0.125 m); kinetic energy under 1% of its
# 3768 J peak from 2.5 s, 0.34% at 3 s; total energy 21,100 -> 2,866 J, falling at every
# frame. Frames (the README sheet): the wall bursts around the ball by 0.4 s and comes
# down in slabs and chips on both sides of it; pieces lie on the floor (the last PLY's
# lowest vertex 2.5 mm under it, 13 over 1 mm; none inside the ball). Profile (shares
# of the profile's total): fragment contact 49% (narrow phase 46%), viscous solve 16%,
# ground 12%, the ball 8%, fracture test 6%, rendering 4%.
# Against wall_heavy.yaml, the same wall under a 50x heavier ball (bench/scene_checks.py):
# wall_heavy ends in more fragments (107 against 105; the check passes) and a little less
# crack surface (18.6 against 18.9 m^2; that check fails by 1.6%). Copies
# with the step 2% shorter and longer (`integrator.safety` 0.88, 0.92; `nice -n 5 fracture
# --threads 1 run COPY --no-render`, the same law (this scene's 0.88 copy on the build
# before the face-plane cull, docs/contact.md), beside CI and each other, load 3 to 6):
# this scene 103 and 112 fragments, 18.9 and 19.9 m^2; wall_heavy 114 and 123, 18.7
# and 18.5 m^2. Over the three steps wall gives 103 to 112 fragments (mean 107) and 18.9
# to 19.9 m^2 (19.2), wall_heavy 107 to 123 (115) and 18.5 to 18.7 m^2 (18.6): the heavier
# ball breaks the wall into more pieces at every step, with a little less crack surface.
# All six fall in energy at every frame (the 0.88 copy of this scene rose 1,850 J between
# two frames under the node test); five are at rest at 3 s (0.16% to 0.91% of the peak
# kinetic energy), wall_heavy's 0.88 copy is not (1.53%: a 13 kg chip flung 19 m out
# still rolls at 3.3 m/s).
# Earlier runs and settings: docs/scenes.md, "wall".
name: wall
duration: 3.0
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
