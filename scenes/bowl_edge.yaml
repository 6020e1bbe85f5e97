# Paper Fig. 13: a clay bowl falling about 1 m onto its edge. Paper: it fails first along
# the leading edge, then develops vertical cracks, then breaks into several large pieces.
# The bowl is bowl_*.yaml's (same mesh: 665 nodes, 1916 elements), turned 105 degrees
# about x so the mouth faces sideways and a little down: the outer corner of the rim is
# the lowest point and strikes first, the rim plane 75 degrees from the floor. (Below 90
# degrees the spherical wall, not the rim, touches first: at 75 degrees the contact is
# 15 degrees of arc, 2.6 cm, short of the rim.) It starts 3 mm above the floor at
# 4.43 m/s, the speed of a 1 m fall (sqrt(2 g h)).
# Material: Table 1's own Fig. 13 row, unchanged (comparison bowl: lambda 0, mu 5.29e7,
# phi 0, psi 198, rho 1013, tau 106), integrated with imex (docs/integrators.md; the
# default, auto, chooses imex too), with the paper's snapping (5 mm, 0.1 rad, the
# defaults). Measured 2026-12-18 (`nice -n 10 fracture run scenes/bowl_edge.yaml
# --no-render --profile`, load 9 to 14; frames drawn after by `fracture render`): runs
# to its end, 69,801 steps, the step 1.49e-6 s at the start and never below 1.43e-6 s
# (0.96; the stiffer row's wave speed, 323 m/s against the bowls' 102, makes it 3.2x
# smaller than theirs), no mass added, 392 s; 1916 -> 2184 elements, 13 fragments, 5 over
# 1% (59.1, 32.5, 3.4, 2.3, 1.4%); energy 8.91 -> 1.83 J, falling at every frame.
# Sequence (its contact sheet in the README until 2026-12-23): chips fly from the struck rim by 10 ms, a
# crack runs across the wall and by 25 ms the bowl is two large pieces and chips, which
# settle against each other on the floor. With snap_angle 0.25 and min_volume_fraction
# 0.25 (this scene's until then; rendered, 218 s at load 7 to 9): 71,867 steps, 10
# fragments, 7 over 1% (58.6, 29.8, 3.7, 2.6, 2.0, 1.9, 1.3%), energy 8.91 -> 2.72 J.
# Until 2026-12-18 this scene used the bowls' material (Table 1's bowl row, tau 33.1);
# the measurements further below are from then.
# Measured (2026-12-15, the shared 2-core machine, load average 4.3-5.2):
#   fracture run scenes/bowl_edge.yaml --no-render --profile
#  - elements 1916 -> 2132, nodes 665 -> 1129; 82,188 steps (automatic step 2.95e-6 s,
#    1.16e-6 s after the first splits); 134 node splits, 35 declined, 198 pinched nodes
#    separated.
#  - sequence: no split by 5 ms; at 10 ms a crack runs along the struck rim (frame 2);
#    by 15 ms the leading edge is in chunks (7 fragments); by 25 ms cracks have run up
#    the wall from it and split it along meridians (12 fragments); 19 fragments at
#    50 ms, unchanged to the end, the pieces sliding and spreading over the floor.
#  - end (0.1 s): 19 fragments, 8 over 1% of the volume (22.4, 17.6, 15.8, 15.4, 10.3,
#    5.7, 4.1, 3.7%): five large pieces and a few chips.
#  - total energy 8.91 -> 2.84 J; it rose once, by 0.33 J (kinetic +0.44 J), between
#    40 and 45 ms while fragments separated (14 -> 15), then fell again; no stability stop.
#  - wall time 48 s with --no-render, 44 s rendered (20 frames, 640x360, 4 spp).
# Under the potential contact law (docs/contact.md, 2026-12-18, load 13 to 20): at a
# fixed 5e-7 s (a copy of this scene with integrator.time_step: 5.0e-7, --no-render) it
# runs to its end: 200,000 steps, 1916 -> 2127 elements, 10 fragments (8 over 1%), energy
# 8.91 -> 2.09 J falling at every frame (bench/scene_checks.py 2 of 2). (With k V^2 / 2 on the ground it
# stopped at 16.8 ms, and at 18.0 ms with self: never, for an inverted element; the
# automatic-step run below was not repeated under the new law.)
# At the automatic step under the potential law with mass scaling (2026-12-18, `nice -n 10
# fracture run scenes/bowl_edge.yaml --no-render`, load 7): runs to its end, 27,016 steps,
# 20 s; first step 3.90e-6 s, smallest 3.68e-6 s (0.94 of the first; dt at frame ends),
# no mass added; 1916 -> 2121 elements, 19 fragments, 10 over 1% (22.2, 18.7, 15.8, 12.7,
# 9.6, 6.2, 5.7, 5.1, 1.8, 1.0%); energy 8.91 -> 1.89 J, falling at every frame.
# The paragraphs below are the paper law's (contact.law: paper).
# Fragment-fragment contact (contact.self: auto, the default) is the likely source of the
# 0.33 J rise, and is fragile here: with the step fixed at 5e-7 s (less than half this
# run's) the run stops at t = 0.01035 s, just after the first 49 splits: "runaway energy:
# total 33.84 J against 8.907 J at the start (scale 8.01 J)"; at that step with self:
# never it runs stably (checked to 0.03 s), and at the automatic step with self: never the
# energy falls at every frame (15 fragments, 7 over 1%). Kept self: auto, so the pieces
# collide with each other; the fault is in collide/, reported, not fixed in the scene.
# Toward rest (2026-12-23): a copy with `duration: 1.5` and `frame_rate: 30`, with the
# default restitution on the floor and between pieces (collide/restitution.hpp), rendered
# (`fracture run COPY --profile`, 2 threads, load 1 to 2): 350 s, 1,048,624 steps, no
# mass added; 13 fragments, 5 over 1%, 1916 -> 2184 elements; total energy 8.91 -> 0.61
# J, falling at every frame. Not at rest: kinetic energy 3.6% of its 8.0 J peak at 1.5 s
# (0.41% at 1.0 s), because one half keeps rolling on its rim (nothing resists rolling).
# Since 2026-12-23 the scene runs 1.5 s at 30 fps with `rolling_resistance: 0.1` on the
# floor (collide/rolling_resistance.hpp, docs/contact.md): a departure from the paper,
# which has no rolling resistance, and large for hard materials (whose coefficients are
# of order 0.001 to 0.01), chosen to stop the halves rocking within 1.5 s. Measured (`nice -n 5 fracture
# run COPY --profile --threads 1`, rendered, load 4 to 13, two other runs beside it):
# 1,045,172 steps, 2,230 s, no mass added; 1916 -> 2268 elements, 6 fragments, 5 over 1%
# (55.3, 30.7, 7.5, 3.7, 2.8%); total energy 8.91 -> 0.30 J, falling at every frame;
# kinetic energy 0.035 J at 1.5 s, 0.43% of its 8.0 J peak (bench/scene_checks.py: 3 of 3
# pass). The chips lie still by 1.5 s; the two halves still rock a little in the last
# frames (0.035 J of kinetic energy in all), apart from each other on the floor. The couple also acts through the impact, its
# angular impulse mu_r R times the floor's: the fragments differ from the run without it
# (13, 5 over 1%: 59.1, 32.5, 3.4, 2.3, 1.4%). Beside it, same command: 0.03 -> 11
# fragments, 5 over 1% at 0.23 s (stopped there, not run to rest); 0.3 -> 4 fragments, 3 over 1% (76.8,
# 15.7, 7.5%), kinetic energy 0.12% of its peak at 1.5 s (1,046,423 steps, 2,215 s).
name: bowl_edge
duration: 1.5
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity: docs/integrators.md
  time_step: auto
materials:
  clay:
    lambda: 0               # Table 1, Fig. 13 (comparison bowl)
    mu: 5.29e7
    phi: 0
    psi: 198
    density: 1013
    toughness: 106
bodies:
  - name: bowl
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [0, 0, 0.1]   # rim corner 3 mm above the floor
    orientation: {axis: [1, 0, 0], angle_deg: 105}
    velocity: [0, 0, -4.43] # a 1 m fall
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.4
    rolling_resistance: 0.1 # not in the paper: stops the halves rolling on their rims
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.5, -0.35, 0.25], look_at: [0, 0.02, 0.07], fov_deg: 40}
  bodies:
    bowl: {color: [0.62, 0.30, 0.16], roughness: 0.5}
