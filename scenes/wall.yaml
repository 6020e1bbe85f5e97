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
# Measured (2026-12-25, with the in-reach step, the default since that day, and the
# dampers' caps at the step being taken; `python3 bench/scene_benchmark.py ... --jobs 2
# --threads 1 --keep out`, which runs each scene with `--no-render` and then rendered, two
# scenes at a time on the 2 cores, load 2): 243,403 steps, 9.0 min for the run alone and
# 9.6 min rendered; step 2.0e-5 s at the start (the ball's and the floor's rows not yet in
# reach) and 1.04e-5 s at the smallest, no mass added; 89 fragments, 16 over 1% of the
# wall (28.3, 14.0, 8.0, 7.5, 4.6%, ...), 1253 -> 1974 elements, 422 -> 1661 nodes (the
# paper's wall ended at 6892 / 8275: this scene's wider snapping grows the mesh less),
# 17.5 m^2 of crack surface; the ball stops among the debris at 0.8 s, its centre at
# y = 0.86 m (the wall's face at 0.125 m); kinetic energy under 1% of its 3957 J peak only
# at 3 s (0.93%: pieces still settle at the right end until then); total energy 21,100 ->
# 5,508 J, falling at every frame. Frames (the README sheet): the wall bursts around the
# ball by 0.4 s; a slab at its right end stands until 1.7 s and falls by 2.1 s; a stub
# stands at its left end on the fixed base; pieces lie on the floor (the last PLY's lowest
# vertex 2.3 mm under it, 7 over 1 mm) and against the ball (the deepest 6.8 mm inside its
# sphere: the penalty's sink under the debris it rests against). Profile (shares of the
# simulation's stage time): fragment contact 60% (narrow phase 56%), viscous solve 16%,
# ground 9%, fracture test 6%, the ball 4%.
# Against wall_heavy.yaml, the same wall under a 50x heavier ball (bench/scene_checks.py):
# wall_heavy ends in more fragments (145 against 89) and more crack surface (20.6 against
# 17.5 m^2); both checks pass. Under the largest-step cap the count moved by a fifth with
# the cap alone (docs/integrators.md, "Contact rows in reach").
# Again the same day, after the viscous solve's warm start came to follow nodes that
# chatter at the step's own frequency (docs/integrators.md "Imex"; it changes the bits
# of every imex run): run for 3 s (`python3 bench/scene_benchmark.py ... --no-render
# --keep DIR --jobs 2 --threads 1`, load 2) the same 243,403 steps and 89 fragments (16
# over 1%), but the kinetic energy at 3 s was 1.23% of its peak, over the 1% the at-rest
# check allows, the debris still settling (1.2% to 1.5% from 2.7 s on). So the run lasts
# 4 s since then. At 4 s (the same command, beside wall_heavy, load 2; 11.5 min, the
# frames drawn afterwards from its PLYs by `fracture render`, the README sheet): 328,183
# steps, 89 fragments, 16 over 1% (28.3, 14.0, 8.0, 7.5, 4.6, 3.2%), 1253 -> 1974
# elements, 17.5 m^2 of crack surface, the ball at rest at y = 0.86 m; kinetic energy
# under 1% of its 3957 J peak from 3.13 s, 0.21% at 4 s; total energy 21,100 -> 5,485 J,
# falling at every frame. Profile: fragment contact 59% (narrow phase 56%), viscous
# solve 16%, ground 11%, fracture test 6%, the ball 3%.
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
