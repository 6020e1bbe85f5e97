# Paper Fig. 9a: an adobe wall fixed to the ground, struck by a wrecking ball (a
# 511 kg steel sphere, a dynamic rigid body thrown at 6 m/s): it develops a network of
# cracks. The mesh starts near the paper's size (paper: 338 nodes, 1109 elements;
# here mesh_size 0.15 gives 422 nodes, 1253 elements).
# Material: Table 1's wall #1 values unchanged (lambda 6.03e8, mu 1.21e8, phi 3015,
# psi 6030, rho 2309, tau 6030); with 0.15 m elements tau = 6030 N is a stress of about
# 6030 / 0.15^2 = 270 kPa, an adobe-like tensile strength.
# Step: automatic, with the viscous stress implicit (`method: imex`, docs/integrators.md):
# with symplectic Euler Table 1's psi 6030 bounds the step at 3.5e-6 s and it fell to
# 1.29e-6 s within 0.013 s (83,340 steps for the run). Measured 2026-12-18, `nice -n 5
# fracture run <this scene> --no-render --profile` (load 11 to 12): first step 1.80e-5 s,
# smallest 1.21e-5 s (0.67 of the first), 7,894 steps, 85 fragments, 1253 -> 1755
# elements, no mass added, total energy falling every frame (bench/scene_checks.py);
# 69 s, 70% of it fragment contact. `fracture check` prints what sets the step (here
# the elements 40%, fragment contact 41%, the ground 16%, the ball 3% of omega^2).
# The cracks differ from the symplectic run's: 85 fragments, the largest 16% of the
# wall, against 70 and 30% at its 83,340 steps (the cause is not isolated).
# Departures: snapping is scaled to the coarse mesh (snap_distance 0.05 m, paper 5 mm; snap_angle
# 0.3 rad, paper 0.1; min_volume_fraction 0.3) to avoid slivers. Measured with the
# paper's snapping (5 mm, 0.1 rad, min_volume_fraction 0.1; 2026-12-18, `nice -n 10
# fracture run` of a copy without those keys, --no-render, load 9 to 10): by 13.3 ms the
# mesh had grown from 1253 to 12,744 elements (the paper's wall ended with 8,275) in 54
# fragments, mass scaling's 1% budget ran out at 9.0 ms and the step fell from 1.80e-5
# to 3.65e-7 s (0.02 of the first): 13,502 steps for 14.6 ms, stopped there. At this
# mesh size 5 mm is a tenth of an element. Fragment contact is on
# (an earlier build, before contact allowances, ran away at 9.4 ms with it).
# Measured (bench/scene_benchmark.py, 2 cores at load 3 to 4, 2026-12-15): 1253 -> 1838
# elements, 422 -> 1426 nodes, 83,340 steps; the wall stands with a network of cracks
# around the ball and a broken-out patch: 70 fragments, 13 over 1% of the wall (largest
# 30%); 124 s with --no-render (71% of it fragment contact), 128 s rendered (640x360).
# Runs to rest (2026-12-23): 3 s at 30 fps (the video plays in real time). Measured on
# this scene at 3 s, rendered (`nice -n 10 fracture --threads 1 run <this scene>
# --profile`, load 8 to 12 beside other work): 291,152 steps, 41 min, step 1.80e-5 s at the
# start and 1.03e-5 s at the smallest (0.57 of the first), no mass added. The wall comes
# down and its pieces scatter: 119 fragments, 15 over 1% of the wall (19.6, 18.8, 8.5,
# 7.1%, ...), 1253 -> 1962 elements, 422 -> 1713 nodes (the paper's wall ended at 6892
# nodes / 8275 elements; this scene's wider snapping, above, grows the mesh less). Kinetic energy 0.16% of its 4474 J peak at
# 2.5 s and 0.11% at 3 s (at rest; 12% at 1.17 s, 1.6% at 1.87 s); total energy 21,100 ->
# 4,526 J, falling at every frame (`python3 bench/scene_checks.py`: 3 of 3 for wall).
# The ground's and the pieces' `restitution` are the default 0.3 (collide/restitution.hpp;
# a 2 s copy without the damper still had 22.7% of its peak, pieces hopping 1.6 m high).
# I looked at the frames: the debris lies on the floor, nothing sinks into it or passes
# through another piece. The ball still rolls at 1.8 m/s at 3 s (a rigid obstacle: its
# energy is not the bodies' kinetic energy, and nothing resists its rolling). Profile (on
# the build before the contact's edge axes and path bounds, which keep the bits and cut
# fragment contact by about 16% on one thread, docs/contact.md): fragment contact 46%,
# viscous solve 24%, ground 14%, fracture test 6%, rendering and PNG 4%.
# The ball's rolling resistance (2026-12-24): `rolling_resistance: 0.3` on the ball
# (collide/obstacle_contact.hpp, docs/contact.md, not in the paper; as wall_heavy's). The
# law decelerates a rolling ball at (5/7) mu_r g = 2.1 m/s^2. Measured on this scene at
# 3 s (`nice -n 5 fracture --threads 1 run <this scene> --no-render --profile`, load 6 to
# 10): 291,152 steps, 24.4 min; the ball at rest from 1.5 s at y = 2.37 m (the wall's face
# at 0.125 m), in the picture (it was at 5.56 m and rolling at 3 s above); 119 fragments,
# 14 over 1% of the wall (19.6, 19.3, 8.5, 7.1%, ...), 1253 -> 1955 elements, no mass
# added; kinetic energy 0.08% of its 4401 J peak at 3 s (1.2% at 2.0 s, 0.32% at 2.4 s);
# bench/scene_checks.py 3 of 3 for wall. Profile: fragment contact 48%, viscous solve 20%,
# ground 19%.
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
    motion: dynamic
    density: 7800          # 511 kg
    position: [0.2, -0.4, 0.75]
    velocity: [0, 6, 0]
    rolling_resistance: 0.3   # not in the paper: stops the ball rolling (header)
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [2.2, -3.4, 1.6], look_at: [0, 0, 0.55], up: [0, 0, 1], fov_deg: 40}
