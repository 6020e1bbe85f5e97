# Paper Fig. 14 in spirit ("The End": breakable objects that fracture on each other):
# two clay bowls flung at each other in mid-air collide rim to rim and both break before
# either touches the floor (4-5 cm below them); the pieces fly apart and fall.
# bowl_a (orange) moves at +4 m/s, tipped 20 degrees about x; bowl_b (grey) at -3.5 m/s,
# tipped -30 degrees about x, 1.5 cm aside in y and 1 cm higher, so the rims meet
# off-centre and at an angle (not a mirror image). Same bowl as bowl_3.yaml and
# bowl_edge.yaml, material as bowl_3.yaml (Table 1 bowl elasticity, density and
# viscosity, toughness 33.1 = bowl #3; bowl_edge has since taken its own Fig. 13 row).
# Table 1's Fig. 14 row (lambda 0, mu 9.21e8, phi 0, psi 9.2, rho 705, tau 73.6; the
# paper's stiff letters) is not used: measured 2026-12-23 on a copy of this
# scene with all six values swapped in and all else kept (`fracture check COPY`; then
# `nice -n 5 fracture --threads 1 run COPY --no-render --profile`, the copy at 0.15 s and
# 100 fps, load 6 to 9 with other work beside it):
#  - step: E = 1.84e9 Pa (193x), wave speed 1616 m/s (15.8x), so the automatic step is
#    2.99e-7 s (imex; bound 3.32e-7, 92% of it the elements), 15.8x below this scene's
#    4.72e-6 s. `method: auto` would pick symplectic Euler (bound 3.22e-7 s; imex gains
#    only 1.03x at psi 9.2, under its 3x rule). check's estimate: 502,396 steps for
#    0.15 s and 4,019,165 for 1.2 s (this scene: 254,255). Its first 10 ms, back to back
#    at load 6 to 7: symplectic Euler 37,615 steps, 159 s, 170 fragments; imex 36,260,
#    151 s, 167 (contact 78% and 63% of the time there), so auto would not be cheaper
#    through the impact; the copy keeps imex, as this scene.
#  - the 0.15 s run: runs to its end, 553,504 steps, 33.5 min; step 2.99e-7 s at the
#    start, 2.71e-7 s from the first splits on (0.91; dt at frame ends), no mass added;
#    3832 -> 5752 elements, 1330 -> 4159 nodes; energy 9.17 -> 3.79 J, falling at every
#    frame (`bench/scene_checks.py`: ran to its end, energy never rises; at rest fails,
#    kinetic energy still 32% of its peak at 0.15 s). Profile: viscous solve 39%,
#    fragment contact 30%, fracture test 20% (largest v+/tau 2.11).
#  - it shatters: 167 fragments at 10 ms, 185 from 60 ms on (none after), 25 over 1% of
#    the two bowls (largest 9.3, 5.9, 5.5, 4.2%) and 94 under 0.1%; bowl_a 95 pieces (20
#    over 1% of it, largest 11.0%), bowl_b 90 (14, largest 18.5%). The frames: the orange
#    rim crumbles where the rims meet, the grey bowl cracks across into curved plates,
#    and the pieces heap where the bowls met under a spray of chips, where this scene's
#    bowls each split in two and fly apart (5 fragments, 4 over 1%: 31.4, 25.5, 24.5,
#    18.5%). Why: the impact stress rho c v / 2 (v = 7.5 m/s closing) is 4.3e6 Pa, 6x the
#    strength tau means at this mesh (6.85e5 Pa, `fracture check`; fracture energy
#    9.3 J/m^2), where the bowl row's 3.9e5 Pa is 1.3x its 3.08e5 Pa.
#  - cost to 1.2 s: about 4.4 million steps (10.8x this scene's 411,868), 4.5 h at the
#    0.15 s run's 275 steps/s and up to 9 h at the rate this scene's whole 1.2 s ran
#    (137 steps/s, resting contact), against 50 min; not run, so whether the 185 pieces
#    come to rest by 1.2 s is not known.
#  The scene keeps the bowl row: the Fig. 14 row is the letters' material, a different
#  body, and on these 1.5 cm bowls it turns "two bowls break each other" into a shatter
#  into mesh-sized chips at 5 to 10x the cost of the run to rest. It runs stably
#  (energy falling, no mass added), so a 0.15 s variant is affordable (about 35 min).
# Tried first: a clay block (6 cm cube, edge first) against the bowl at 4 m/s each: the
# bowl's rim broke, the block bounced off intact; a bowl's rim against the other's
# outer wall (tipped 60 degrees about y): only the rim-struck bowl broke.
# Viscosity: Table 1's (phi 264, psi 397) with imex since 2026-12-18, as bowl_*.yaml.
# Measured (`nice -n 10 fracture run scenes/collide.yaml --no-render`, load 7 to 8): runs
# to its end, 32,809 steps, 139 s; step 4.72e-6 s at the start, smallest 4.56e-6 s (0.97;
# dt at frame ends), no mass added; 3832 -> 3933 elements, 6 fragments in all, 5 over 1%
# of the two bowls (31.1, 25.7, 18.9, 16.0, 8.2%); energy 13.18 -> 5.54 J, falling at
# every frame. With the paper's snapping (5 mm, 0.1 rad, the defaults; this scene had
# snap_angle 0.25 and min_volume_fraction 0.25 until 2026-12-18), same command, load 9
# to 14: runs to its end, 48,841 steps, 171 s; smallest step 2.89e-6 s (0.61 of the
# first), no mass added; 3832 -> 4061 elements, 5 fragments, 4 over 1% (31.4, 25.5,
# 24.5, 18.5%); energy 13.18 -> 6.11 J, falling at every frame.
# Runs to rest (2026-12-23): 1.2 s at 30 fps (real time), the camera drawn back to keep
# the scattered pieces in view. Measured on this scene (`nice -n 10 fracture --threads 1
# run <this scene> --profile`, rendered with the scene's earlier camera, load 4 to 12
# beside other work; the frames then drawn again with `fracture render DIR --camera
# 0.4,-1.25,0.6,0.4,0.2,0.05,40`, this camera): 411,868 steps, 50 min, step 4.72e-6 s at
# the start and 2.89e-6 s at the smallest (0.61), no mass added; 3832 -> 4058 elements,
# 5 fragments, 4 over 1% of the two bowls (31.4, 25.5, 24.5, 18.5%; all from the first
# 0.15 s); kinetic energy 0.30% of its 11.5 J peak at 1.2 s (at rest; 6.1% at 1.0 s),
# total energy 13.18 -> 1.19 J, falling at every frame (`python3 bench/scene_checks.py`:
# 3 of 3). I looked at the frames: the orange bowl's two halves rest against each other
# upside down, the crack between them open at the top; the grey bowl's halves lie 0.9 m
# apart; nothing sinks into the floor or into another piece. Profile: fragment
# contact 44%, viscous solve 40%, fracture test 9%, ground 2%, rendering 1%.
# Everything below is at viscosity / 100 with symplectic Euler.
# Step: automatic. Measured 2026-12-18 (this scene, mass scaling on by default,
# `nice -n 10 fracture run scenes/collide.yaml --no-render`, 2 cores at load 7): ran to
# its end, 68,085 steps (150,000 at the old fixed step), 106 s; first step 3.90e-6 s,
# smallest 2.05e-6 s (0.52 of the first, from the first splits on; dt at frame ends), no
# mass added (no element fell below the 1.95e-6 s target); 3832 -> 4084 elements,
# 15 fragments, 11 over 1% of the two bowls (19.9, 19.2, 19.1, 12.8, 11.7, 4.4, 3.8, 2.9,
# 2.6, 1.8, 1.6%); total energy 13.18 -> 5.22 J, falling at every frame. The
# measurements below are from the fixed step.
# Departures (history):
#  - the step was fixed at 1e-6 s (0.3 of the initial bound, 3.28e-6 s). With the
#    automatic step the second try above (self contact on, as here) stopped at
#    t = 0.01193 s (step 8950, dt 2.78e-7 s): "runaway energy: total 328.5 J against
#    13.24 J at the start (scale 11.53 J)"; with self: never it ran to 0.12 s, but the
#    step followed the slivers of remeshing down to 3.45e-7 s (318,337 steps, 3 min 20 s).
#    At 1e-6 s this scene runs to the end with the energy falling at every frame, with
#    self contact on (kept: fragments of one bowl do not pass through each other) or off
#    (19 fragments, 115 s).
# Measured (2026-12-15, the shared 2-core machine, load average 3.9-4.3):
#   fracture run scenes/collide.yaml --no-render
#  - elements 3832 -> 4176, nodes 1330 -> 2030; 150,000 steps; 203 node splits, 306
#    pinched nodes separated.
#  - sequence: the rims meet within 5 ms (kinetic energy 11.53 -> 8.88 J); first splits
#    between 5 and 10 ms; 6 fragments at 15 ms, 11 at 25 ms, 14 at 30 ms; the pieces
#    fly apart and reach the floor from about 0.125 s.
#  - end (0.15 s): 19 fragments, 13 over 1% of the two bowls' volume. bowl_a: 12 pieces,
#    9 over 1% of its volume (34.1, 26.6, 14.9, 6.3, 4.4, 3.7, 3.4, 3.3, 2.6%); bowl_b:
#    7 pieces, 4 large (53.8, 16.2, 15.1, 13.4%) and a 1.4% chip.
#  - total energy 13.18 -> 5.56 J, falling at every frame; no stability stop.
#  - wall time 134 s with --no-render, 149 s rendered (30 frames, 640x360, 4 spp); the
#    two runs end in the same state hash.
name: collide
duration: 1.2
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
  camera: {position: [0.4, -1.25, 0.6], look_at: [0.4, 0.2, 0.05], fov_deg: 40}
  bodies:
    bowl_a: {color: [0.62, 0.30, 0.16], roughness: 0.5}
    bowl_b: {color: [0.45, 0.47, 0.5], roughness: 0.6}
