# Paper Fig. 14 in spirit ("The End": breakable objects that fracture on each other):
# two clay bowls flung at each other in mid-air (4-5 cm above the floor) collide rim to
# rim and crack each other; the pieces fly apart and fall.
# bowl_a (orange) moves at +4 m/s, tipped 20 degrees about x; bowl_b (grey) at -3.5 m/s,
# tipped -30 degrees about x, 1.5 cm aside in y and 1 cm higher, so the rims meet
# off-centre and at an angle (not a mirror image). Same bowl as bowl_3.yaml and
# bowl_edge.yaml. The run lasts 2.0 s at 30 frames per second (real time), until the
# pieces lie still.
#
# Material: Table 1's bowl row, bowl #3's (lambda 2.65e6, mu 3.97e6, phi 264, psi 397,
# rho 1013, tau 33.1), not Table 1's own Fig. 14 row. Snapping is the paper's (5 mm,
# 0.1 rad: the defaults).
# Departures from the paper, each measured (the runs: docs/scenes.md, "collide"):
# - the Fig. 14 row (lambda 0, mu 9.21e8, phi 0, psi 9.2, rho 705, tau 73.6: the
#   paper's stiff letters) is not used. On these 1.5 cm bowls it turns "two bowls break
#   each other" into a shatter into mesh-sized chips at a 15.8x smaller step: measured
#   2026-12-23 (before the fix of the damper between pieces) on a copy with the six
#   values swapped in (`nice -n 5 fracture --threads 1 run COPY --no-render --profile`,
#   0.15 s): 553,504 steps, 33.5 min, 185 fragments by 60 ms (25 over 1%), energy
#   falling at every frame, so about 4.5 to 9 h to rest against this scene's minutes.
#   The impact stress rho c v / 2 (7.5 m/s closing) is 4.3e6 Pa, 6x the strength that
#   tau means at this mesh (6.85e5 Pa, `fracture check`), where the bowl row's 3.9e5 Pa
#   is 1.3x its 3.08e5 Pa;
# - the default restitution 0.3 on the floor and between pieces (collide/restitution.hpp);
# - the viscous stress integrated implicitly (`method: imex`, docs/integrators.md): with
#   symplectic Euler Table 1's phi and psi hold the step at 1.27e-7 s.
# Measured (2026-12-25, after friction's stick cap came to be shared over the patches at
# a node, docs/contact.md "Friction"; it changes every run with friction; `python3
# bench/scene_benchmark.py ... --no-render --keep DIR --jobs 1 --threads 1`, one scene
# at a time beside the glass's run, load 2; the frames drawn afterwards from its PLYs by
# `fracture render`, the README sheet): 414,406 steps (414,413 before), 6.7 min; 5
# fragments, 4 over 1% of the two bowls (30.7, 25.0, 25.0, 19.3%, as before): each bowl
# ends in two halves; kinetic energy under 1% of its 11.5 J peak from 1.53 s, 0.14% at
# 2.0 s (0.35% before), the halves still rocking against each other (0.01% to 0.36% over
# the last 0.5 s); total energy 13.18 -> 0.82 J, falling at every frame; 3.53
# conjugate-gradient iterations a step (3.82). Profile (shares of the stage time):
# viscous solve 41%, fragment contact 22% (narrow phase 19%), fracture test 18%, ground
# 10%, the step bound 4%.
# Earlier runs and settings: docs/scenes.md, "collide".
name: collide
duration: 2.0
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity: docs/integrators.md
  time_step: auto
materials:
  clay:
    lambda: 2.65e6
    mu: 3.97e6
    phi: 264               # Table 1
    psi: 397               # Table 1
    density: 1013
    toughness: 33.1
bodies:
  - name: bowl_a
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [-0.1, 0, 0.14]
    orientation: {axis: [1, 0, 0], angle_deg: 20}
    velocity: [4, 0, 0]
  - name: bowl_b
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [0.112, 0.015, 0.15]
    orientation: {axis: [1, 0, 0], angle_deg: -30}
    velocity: [-3.5, 0, 0]
contact: {self: auto}     # fragments collide with each other (the default); see the header
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.4
render:
  resolution: [640, 360]
  spp: 4
  # wide: a half rolls 1.2 m
  camera: {position: [0.6, -1.7, 0.75], look_at: [0.6, 0.1, 0.05], fov_deg: 40}
  bodies:
    bowl_a: {color: [0.62, 0.30, 0.16], roughness: 0.5}
    bowl_b: {color: [0.45, 0.47, 0.5], roughness: 0.6}
