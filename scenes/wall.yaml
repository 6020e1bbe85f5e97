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
# Measured (2026-12-24, after the remesh offsets of the ball's contact (collide/
# rigid_contact.hpp), `nice -n 5 fracture --threads 1 run scenes/wall.yaml --profile
# --checkpoint-every 6`, rendered, beside wall_heavy's run, load 2: 5.6 min of wall time,
# the profile's total 337 s): 276,440 steps, step 1.87e-5 s at the start and 1.08e-5 s at
# the smallest (0.58), no mass added; 99 fragments, 18 over 1% of the wall (21.7, 18.2,
# 8.2, 6.0, 4.6%, ...), 1253 -> 1863 elements, 422 -> 1600 nodes (the paper's wall ended
# at 6892 / 8275: this scene's wider snapping grows the mesh less); the ball stops among
# the debris at about 1.1 s, its centre at y = 1.30 m (the wall's face at 0.125 m);
# kinetic energy under 1% of its 3337 J peak from 2.4 s, 0.41% at 3 s (a few pieces
# still slide at up to 0.5 m/s); total energy 21,100 -> 3,189 J, falling at every frame.
# Frames (the README sheet): the wall bursts out around the ball by 0.4 s; its left part
# stands on the fixed base, then topples whole; the right part shatters and its pieces
# spread out along the floor; nothing sinks into the floor. Profile (shares of the wall
# time): fragment contact 40% (narrow phase 37%), viscous solve 24%, ground 14%, fracture
# test 8%, rendering 8%.
# Against wall_heavy.yaml, the same wall under a 50x heavier ball (bench/scene_checks.py):
# wall_heavy now ends in more fragments (106 against 99; the check passes) and about as
# much crack surface (17.1 against 17.5 m^2; that check fails by 3%). Copies with the
# step 2% shorter and longer (`integrator.safety` 0.88, 0.92; `nice -n 5 fracture
# --threads 1 run COPY --no-render`, same build, load 2 to 3): this scene 106 and 106
# fragments, 18.1 and 19.4 m^2; wall_heavy 92 and 135, 18.4 and 20.8 m^2. Over the three
# steps wall gives 99 to 106 fragments (mean 104) and 17.5 to 19.4 m^2 (18.3), wall_heavy
# 92 to 135 (111) and 17.1 to 20.8 m^2 (18.8): the heavier ball breaks a little more on
# average, by less than its own spread over a 2% change of the step. Five of the six
# pass the energy check (energy falling at every frame) and all are at rest (0.03% to
# 0.79% of the peak kinetic energy at 3 s). The 0.92 copy of this scene, which before the
# offsets rose 748 J between two frames (4.0% of the scale) and flung a chip 30 m out, now
# passes; the 0.88 copy still rises 1,850 J between the frames at 0.367 and 0.4 s (9.8%),
# as before: that rise has the other cause, a deep node turning to face the ball,
# measured and left (README Known limits).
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
