# Paper Fig. 1: a slab of glass on two supports, shattered by a heavy weight dropped
# onto it (a 10.1 kg sphere, density 19300, a dynamic rigid body arriving at 8 m/s
# just off the centre): many small pieces near the impact, radial cracks farther out.
# The run lasts 1.2 s at 30 frames per second (real time), until the pieces lie still.
#
# Table 1's glass row, but for tau: lambda = mu = 1.04e8, phi 0, psi 6760, rho 2588
# (E = 2.6e8 Pa, 270x softer than real glass, so the slab bends visibly before the
# weight breaks through). Snapping is the paper's (5 mm, 0.1 rad: the defaults) since
# 2026-12-24.
# Departures from the paper, each measured (the runs: docs/scenes.md, "glass_slab"):
# - toughness 200 N instead of Table 1's 10140: with 3 cm elements 10140 N is a
#   strength of 23 MPa (docs/toughness.md, near real glass's), and the slab did not
#   crack: no crack in 15 ms (largest v+/tau 0.315; 2026-12-18), none or 15 node splits
#   in 10 ms with 10140 and 1500 N under lighter and slower weights;
# - `model: stable_neo_hookean` (docs/method.md) instead of St. Venant-Kirchhoff, whose
#   crushed elements invert: with StVK a 0.8 s copy stopped at 20.05 ms (wider
#   snapping, 2026-12-23) and a copy with the paper's snapping at 18.2 ms (2026-12-18),
#   each when an element crushed over many steps inverted (StVK loses its resistance to
#   compression below about 30% of the rest volume, as the paper notes). The option has
#   the same small-strain law (Table 1's lambda and mu) and pushes a crushed element back;
# - `rolling_resistance: 0.05` on the floor (collide/rolling_resistance.hpp): without it
#   a 0.8 s copy (2026-12-23, before the fix of the damper between pieces) kept 2.6% of
#   its peak kinetic energy, shards still rolling; 0.1 threw a crumb 11 m up;
# - `rolling_resistance: 0.2` on the weight (collide/obstacle_contact.hpp): before the
#   fix of the damper between pieces (2026-12-23) the weight was thrown back up 0.58 m,
#   landed beside a support and rolled out of the picture at 0.44 m/s (0.13 would stop
#   it, 0.2 within 7 cm). With the fix it rose only 0.16 m and landed under the hole
#   (0.33 m in the run of 2026-12-24, and it rolled out between the supports and
#   stopped at 1.0 s; in the latest run below 0.30 m, and it lands beyond the slab's far
#   edge and rolls 0.95 m out, still from 1.1 s), and still needs the key: a copy without it (2026-12-24, the command below,
#   `--no-render`) lands on the floor at 0.8 s and still rolls at 0.07 m/s under the
#   pieces at 1.2 s, pushing them (kinetic energy 1.55% of the peak at 1.0 s, 0.65% at
#   1.2 s; 143 fragments, 10 over 1%);
# - the default restitution 0.3 on the floor and between pieces (collide/restitution.hpp);
# - the viscous stress integrated implicitly (`method: imex`, docs/integrators.md): with
#   symplectic Euler Table 1's psi 6760 holds the step at 3.5e-7 s, against 5.12e-6 s.
# Measured (2026-12-25, after friction's stick cap came to be shared over the patches at
# a node, docs/contact.md "Friction"; it changes every run with friction; `fracture
# --threads 1 run scenes/glass_slab.yaml --no-render --profile`, beside the other
# scenes' runs, load 2: 47.5 min, against 44.8 min before it; the frames drawn
# afterwards from its PLYs by `fracture render`, the README sheet): 511,009 steps, first
# step 6.51e-6 s, 2.35e-6 s at the end, 0.14% of the slab's mass added (mass scaling's);
# the slab breaks through within the first frame: 1620 -> 6460 elements, 574 -> 4141
# nodes; 133 fragments, 13 over 1% of the slab (16.7, 16.7, 15.6, 8.6, 7.7%, ...); the
# 30 within 0.1 m of the impact average 11.5 cm^3, the 104 farther out 42.8 cm^3
# (bench/scene_checks.py); the weight's centre rebounds to 0.355 m (0.248 m before),
# lands behind the slab and rolls to rest 0.52 m out from 1.03 s; kinetic energy under
# 1% of its 16.2 J peak from 0.8 s, 0.14% at 1.2 s; total energy 355.4 -> 10.6 J,
# falling at every frame; 8.00 conjugate-gradient iterations a step against 9.24. Frames
# (the README sheet): the slab breaks through under the weight; its plates fall between
# the supports and stand wedged there or lean on them, crushed bits and chips around, at
# rest. Profile (shares of the stage time): viscous solve 39%, fragment contact 26%
# (narrow phase 24%), ground 10%, fracture test 9%, the supports 7%.
# Earlier runs and settings: docs/scenes.md, "glass_slab".
name: glass_slab
duration: 1.2
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity at the elastic step: docs/integrators.md
  time_step: auto
materials:
  glass:
    lambda: 1.04e8
    mu: 1.04e8
    phi: 0
    psi: 6760 # Table 1
    model: stable_neo_hookean # not the paper's StVK, which inverts here (header)
    density: 2588
    toughness: 200
bodies:
  - name: slab
    shape: {type: box, size: [0.4, 0.4, 0.03]}
    mesh_size: 0.03
    material: glass
    position: [0, 0, 0.115]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
    rolling_resistance: 0.05 # not in the paper: stops the shards rolling (header)
  - type: box
    name: support_left
    size: [0.06, 0.5, 0.1]
    position: [-0.17, 0, 0.05]
    friction: 0.5
  - type: box
    name: support_right
    size: [0.06, 0.5, 0.1]
    position: [0.17, 0, 0.05]
    friction: 0.5
  - type: sphere
    name: weight
    radius: 0.05
    motion: dynamic
    density: 19300
    rolling_resistance: 0.2 # not in the paper: stops the weight rolling off (header)
    position: [0.01, 0.02, 0.182]
    velocity: [0, 0, -8]
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.45, -0.6, 0.55], look_at: [0, 0, 0.1], up: [0, 0, 1], fov_deg: 40}
  bodies:
    slab: {color: [0.55, 0.75, 0.8], roughness: 0.2}
