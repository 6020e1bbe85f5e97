# Paper Fig. 9b: the wall of wall.yaml struck by a wrecking ball 50 times heavier
# (density 390000 instead of 7800: 25.5 t at 6 m/s): the wall shatters down to its fixed
# base. Same mesh (mesh_size 0.15: 422 nodes, 1253 elements; paper 338 / 1109). The run
# lasts 4 s at 30 frames per second (real time), until the debris lies still (3 s
# until 2026-12-25: below).
#
# Table 1's wall #2 row, unchanged: lambda 0, mu 1.81e8, phi 0, psi 18090, rho 2309,
# tau 6030.
# Departures from the paper, each measured (the runs: docs/scenes.md, "wall" and
# "wall_heavy"):
# - snapping scaled to the coarse mesh (snap_distance 0.05 m, paper 5 mm; snap_angle
#   0.3 rad, paper 0.1; min_volume_fraction 0.3). With the paper's snapping wall.yaml's
#   mesh grew from 1253 to 12,744 elements in 13.3 ms and its step fell to 0.02 of the
#   first (5 mm is a thirtieth of an element here);
# - `rolling_resistance: 0.3` on the ball (collide/obstacle_contact.hpp, docs/contact.md):
#   without it the ball rolled out of the picture at 4.2 m/s at 3 s;
# - the default restitution 0.3 on the floor and between pieces (collide/restitution.hpp);
# - the viscous stress integrated implicitly (`method: imex`, docs/integrators.md): with
#   symplectic Euler Table 1's psi 18090 holds the step at 4.2e-6 s, against 2.77e-5 s.
# The ball meets the wall by overlap volume (`method: overlap_volume`), as in wall.yaml
# (its header), since 2026-12-24.
# Measured (2026-12-25, with the in-reach step, the default since that day, and the
# dampers' caps at the step being taken; `python3 bench/scene_benchmark.py ... --jobs 2
# --threads 1 --keep out`, each scene with `--no-render` and then rendered, two scenes at
# a time on the 2 cores, load 2): 198,761 steps (289,127 with every contact row counted
# everywhere), 8.1 min for the run alone and 9.4 min rendered; step 3.08e-5 s at the start
# (the ball's rows not yet in reach) and 1.43e-5 s at the smallest, no mass added; 145
# fragments, 26 over 1% of the wall (10.5, 9.7, 6.5, 6.5, 5.0%, ...), 1253 -> 2042
# elements, 422 -> 1966 nodes (the paper's wall #1 ended at 6892 / 8275), 20.6 m^2 of
# crack surface; the ball stops at about 2.0 s, 4.6 m out, right of the picture; kinetic
# energy under 1% of its 7419 J peak from 2.63 s, 0.32% at 3 s; total energy falling at
# every frame. Frames (the README sheet): the wall breaks out around the ball by 0.4 s and
# down to its fixed base, slabs topple and chips scatter along the ball's path; the last
# PLY's lowest vertex is 5.4 mm under the floor (29 over 1 mm). Profile (shares of the
# simulation's stage time): fragment contact 46% (narrow phase 43%), viscous solve 29%,
# ground 12%, fracture test 7%.
# Against wall.yaml (bench/scene_checks.py): see wall.yaml's header.
# Again the same day, after the viscous solve's warm start came to follow nodes that
# chatter at the step's own frequency (docs/integrators.md "Imex"; it changes the bits
# of every imex run): run for 3 s (`python3 bench/scene_benchmark.py ... --no-render
# --keep DIR --jobs 2 --threads 1`, load 2) the same 198,761 steps and 145 fragments (26
# over 1%), the kinetic energy 0.78% of its peak at 3 s. The run lasts 4 s since then,
# as wall.yaml's. At 4 s (the same command, beside wall, load 2; 8.6 min, the frames
# drawn afterwards from its PLYs by `fracture render`, the README sheet): 265,661 steps,
# 145 fragments, 26 over 1% (10.5, 9.7, 6.5, 6.5, 5.0, 4.3%), 1253 -> 2042 elements,
# 20.6 m^2 of crack surface, the ball 4.6 m out; kinetic energy under 1% of its 7419 J
# peak from 2.87 s, 0.15% at 4 s; total energy falling at every frame. Profile: fragment
# contact 48% (narrow phase 45%), viscous solve 23%, ground 15%, fracture test 6%.
# Earlier runs and settings: docs/scenes.md, "wall_heavy".
name: wall_heavy
duration: 4.0
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity at the elastic step: docs/integrators.md
  time_step: auto
materials:
  adobe:
    lambda: 0
    mu: 1.81e8
    phi: 0
    psi: 18090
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
    density: 390000        # 25.5 t: 50 x wall.yaml's 511 kg
    position: [0.2, -0.4, 0.75]
    velocity: [0, 6, 0]
    rolling_resistance: 0.3   # not in the paper: stops the ball rolling (header)
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [3.4, -1.4, 1.5], look_at: [0, 0.15, 0.55], up: [0, 0, 1], fov_deg: 40}   # from the side: the ball's path
