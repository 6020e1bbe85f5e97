# Paper Fig. 9b: the wall of wall.yaml struck by a wrecking ball 50 times heavier
# (density 390000 instead of 7800: 25.5 t at 6 m/s): the wall shatters. Same mesh
# (mesh_size 0.15: 422 nodes, 1253 elements; paper 338 / 1109).
# Material: Table 1's wall #2 values unchanged (lambda 0, mu 1.81e8, phi 0, psi 18090,
# rho 2309, tau 6030).
# Departures, as in wall.yaml: snapping scaled to the coarse mesh (snap_distance 0.05 m,
# paper 5 mm; snap_angle 0.3 rad, paper 0.1; min_volume_fraction 0.3); fragment contact
# on, as in wall.yaml.
# Step: automatic, with the viscous stress implicit (`method: imex`, docs/integrators.md):
# with symplectic Euler Table 1's psi 18090 bounds the step at 4.2e-6 s and it fell to
# 1.12e-6 s (0.27 of the first) within 0.027 s. Measured 2026-12-18, `nice -n 5 fracture
# run <this scene> --no-render --profile` (load 11): first step 2.77e-5 s, smallest
# 1.46e-5 s (0.53 of the first), 6,250 steps (83,340 with symplectic Euler), 101
# fragments (the largest 16% of the wall), 1253 -> 1867 elements, no mass added, total
# energy falling every frame (bench/scene_checks.py: more fragments and more crack
# surface than wall, 16.2 against 15.8 m^2); 70 s, 67% of it fragment contact.
# With symplectic Euler's 13x more steps it gave 124 fragments (the cause of the
# difference is not isolated).
# Runs to rest (2026-12-23): 3 s at 30 fps (real time). Measured on this scene at 3 s,
# rendered (`nice -n 10 fracture --threads 1 run <this scene> --profile`, load 8 to 12
# beside other work): 218,710 steps, 32 min, step 2.77e-5 s at the start and 1.37e-5 s
# at the smallest (0.49), no mass added. The wall shatters down to its fixed base: 109
# fragments, 20 over 1% of the wall (17.0, 11.2, 11.1, 5.5%, ...), 1253 -> 2002
# elements. Kinetic energy 0.997% of its 7504 J peak at 3 s: just at rest, on a plateau
# near 75 J from 2.9 s, where four pieces of 0.1 to 0.7% of the wall, 11 to 12 m away,
# still roll at 0.8 to 2.3 m/s (from the last two frames' PLY; nothing resists rolling);
# total energy falling at every frame. Against wall.yaml's run of the same length
# (`python3 bench/scene_checks.py`): more crack surface (19.0 against 17.7 m^2) and more
# pieces over 1% (20 against 15), but fewer fragments in all (109 against 119), so the
# check "more fragments than wall" fails; at 0.1 s it held (101 against 85, above). The
# 25.5 t ball leaves the frame rolling at 4.2 m/s. Profile: fragment contact 36%, viscous
# solve 31%, ground 15%, rendering and PNG 7%, fracture test 6%.
# The ball's rolling resistance (2026-12-24): `rolling_resistance: 0.3` on the ball
# (collide/obstacle_contact.hpp, docs/contact.md, not in the paper), against the 4.2 m/s
# at which it rolled out of the picture above. The law decelerates a rolling ball at
# (5/7) mu_r g = 2.1 m/s^2: landed by 0.5 s at about 3.3 m/s it stops by 2.0 s, 4.6 m
# from the wall (just right of the picture, which ends near 3.7 m). 0.1 would
# need 6 s and 13 m. Measured on this scene at 3 s (`nice -n 5 fracture --threads 1 run
# <this scene> --no-render --profile`, load 6 to 8): 218,597 steps, 12.5 min; the ball at
# rest from 2.0 s (its centre still to 1e-4 m from 2.1 s); 110 fragments, 20 over 1% of
# the wall (17.0, 11.2, 11.1, 5.5%, ...), 1253 -> 2003 elements, no mass added; kinetic
# energy of the wall 0.31% of its 7504 J peak at 3 s (1.0% at 2.6 s, 1.3% at 2.8 s);
# bench/scene_checks.py as before: 4 of 5 (more crack surface than wall, 19.1 against
# 17.7 m^2; fewer fragments, 110 against 119). Profile: fragment contact 42%, viscous
# solve 25%, ground 18%, fracture test 9%.
# After the fix of the damper between pieces (2026-12-24: it had acted at the world's
# origin, README Known limits), the same command beside CI (load 3 to 4; 27.5 min, 247 s
# of CPU): 226,747 steps; 83 fragments, 17 over 1% of the wall (21.3, 16.9, 11.8, 7.6%,
# ...), 1253 -> 1828 elements; kinetic energy 0.24% of its 5621 J peak at 3 s, total
# energy falling at every frame. Fewer, larger pieces: the pieces now lose more of their
# parting speed when they hit each other (76 fragments at 0.1 s against 97). wall.yaml
# was not run again, so the comparison with it is open.
# Before (symplectic Euler):
# Measured (bench/scene_benchmark.py, 2 cores at load 3 to 4, 2026-12-15): 1253 -> 2115
# elements, 422 -> 1887 nodes, 83,340 steps; the wall shatters: 124 fragments, 19 over
# 1% of the wall (largest 19%); 169 s with --no-render (81% of it fragment contact),
# 188 s rendered.
name: wall_heavy
duration: 3.0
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
    motion: dynamic
    density: 390000        # 25.5 t: 50 x wall.yaml's 511 kg
    position: [0.2, -0.4, 0.75]
    velocity: [0, 6, 0]
    rolling_resistance: 0.3   # not in the paper: stops the ball rolling (header)
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [3.4, -1.4, 1.5], look_at: [0, 0.15, 0.55], up: [0, 0, 1], fov_deg: 40}   # from the side: the ball's path
