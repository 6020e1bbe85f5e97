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
# Measured (2026-12-24, after the node-by-node step bound, `nice -n 5 fracture --threads 1
# run scenes/wall.yaml --profile --checkpoint-every 6`, rendered, beside one to three other
# processes, load 2 to 4: 14.6 min of wall time, 478 s of CPU): 292,007 steps (357,945
# under the bound before; 96,947 against 118,485 in the first second), step 1.87e-5 s at
# the start and 1.03e-5 s at the smallest (0.55), no mass added; 131 fragments, 24 over 1%
# of the wall (12.6, 9.2, 6.7, 6.5, 5.2%, ...), 1253 -> 2015 elements, 422 -> 1880 nodes
# (the paper's wall ended at 6892 / 8275: this scene's wider snapping grows the mesh less);
# the ball stops among the debris at about 1.1 s, its centre at y = 1.27 m (the wall's face
# at 0.125 m); kinetic energy under 1% of its 3608 J peak from 2.4 s, 0.051% at 3 s; total
# energy 21,100 -> 3,214 J, falling at every frame. Frames (the README sheet): the wall
# bursts out around the ball by 0.4 s; its fixed base stands, its right end falls over
# whole and slides out to the right; the debris lies still from about 2.4 s; nothing sinks
# into the floor or passes through another piece. Profile (shares of the wall time):
# fragment contact 56% (narrow phase 54%), viscous solve 16%, ground 12%, fracture test 6%,
# rendering 4%.
# Against wall_heavy.yaml, the same wall under a 50x heavier ball (bench/scene_checks.py):
# wall_heavy ends in fewer fragments (96 against 131; 83 against 101 under the bound
# before) and less crack surface (17.5 against 20.5 m^2), so the checks "wall_heavy
# breaks more" fail; the paper's heavy ball shatters its wall more. The cause is Table
# 1's two rows, not the ball (2026-12-24, copies run to 3 s, `nice -n 5 fracture
# --threads 1 run COPY --no-render`, load 3 to 4): with the step 2% shorter and longer
# (integrator.safety 0.88, 0.92) this scene gives 106 and 105 fragments, 18.1 and 17.4
# m^2 of crack, wall_heavy 92 and 91, 16.9 and 17.9 m^2; the light ball on wall #2's row
# gives 82 fragments and 15.6 m^2, the heavy ball on wall #1's row 115 and 20.2 m^2. On
# the same row the heavier ball breaks as much or more (row #2: 91 to 96 fragments
# against 82, 16.9 to 17.9 m^2 against 15.6; row #1: 115 and 20.2 m^2, inside the light
# ball's 105 to 131 and 17.4 to 20.5); under the same ball wall #2's row (lambda 0,
# phi 0, psi 18090: three times wall #1's) breaks less. (At safety 0.92 a piece was
# still moving at 3 s, 7.2% of the peak kinetic energy.)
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
    motion: dynamic
    density: 7800          # 511 kg
    position: [0.2, -0.4, 0.75]
    velocity: [0, 6, 0]
    rolling_resistance: 0.3   # not in the paper: stops the ball rolling (header)
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [2.2, -3.4, 1.6], look_at: [0, 0, 0.55], up: [0, 0, 1], fov_deg: 40}
