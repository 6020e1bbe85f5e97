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
# Measured (2026-12-25, after friction's stick cap came to be shared over the patches at
# a node, docs/contact.md "Friction"; it changes every run with friction; `python3
# bench/scene_benchmark.py ... --no-render --keep DIR --jobs 1 --threads 1`, one scene
# at a time beside the glass's run, load 2; the frames drawn afterwards from its PLYs by
# `fracture render`, the README sheet): 250,545 steps (265,661 before), 8.9 min; 144
# fragments, 25 over 1% of the wall (10.7, 9.7, 6.5, 6.5, 5.0%, ...; 145 and 26 before),
# 1253 -> 2043 elements, 422 -> 1951 nodes, 20.4 m^2 of crack surface; the ball stops at
# 2.0 s, 4.6 m out, right of the picture; kinetic energy under 1% of its 7419 J peak
# from 2.5 s, 0.062% at 4 s (0.15% before); total energy falling at every frame; 4.39
# conjugate-gradient iterations a step (4.11). Frames: the wall breaks down to its fixed
# base, slabs topple and chips scatter along the ball's path, at rest. Profile (shares
# of the stage time): fragment contact 46% (narrow phase 43%), viscous solve 23%, ground
# 16%, fracture test 6%, the ball 3%. Against wall.yaml: see wall.yaml's header.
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
