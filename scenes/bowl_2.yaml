# Paper Fig. 11, bowl #2 of four: identical bowls dropped from the same height onto a
# hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 39.6).
# The bowl starts just above the floor moving at 3.5 m/s, as if dropped from 0.62 m.
# Elasticity, density, toughness and viscosity are Table 1's (phi 264, psi 397, since
# 2026-12-18), integrated with `imex` (docs/integrators.md: the viscous stress implicit,
# so it leaves the step bound; symplectic Euler would need a 1.27e-7 s step). Snapping is
# the paper's (5 mm, 0.1 rad: the defaults; min_volume_fraction the default 0.1) since
# 2026-12-18; it had been 0.25 rad and 0.25 to keep remeshing slivers down, which mass
# scaling (docs/integrators.md) now does.
# Since 2026-12-23 the run lasts 1.2 s at 30 frames per second, to rest, with the default
# restitution on the floor and between pieces (collide/restitution.hpp; not in the paper).
# Measured (2026-12-23, `fracture run <copy at 1.2 s, 30 fps> --profile`, rendered, 2
# threads, nice 10 beside a CI build, load 3 to 5): 761 s, 271,087 steps, smallest step
# 0.94 of the first, no mass added; a crack runs through the wall at the first impact but
# the bowl holds together (1 fragment, 1916 -> 2027 elements), then rocks and lies still:
# kinetic energy 0.10% of its 5.0 J peak at 1.2 s; total energy 5.49 -> 0.57 J, falling at
# every frame. Unlike the paper's bowl #2, it does not come apart (the last 0.15 s run
# below, with the paper's snapping, shed only a chip; the one before it broke in two):
# the fragment counts at rest are 1, 1, 2, 20 for bowls 1 to 4, not strictly rising. The paragraphs below are 0.15 s runs.
# Measured with the paper's snapping (`nice -n 10
# fracture run <this scene> --no-render --profile`, load 9 to 14): a chip of under 1%
# comes off: 2 fragments, 1 over 1% of the bowl; 67,794 steps, 219 s; the step fell to
# 2.13e-6 s, 0.45 of the first 4.72e-6 s and below mass scaling's target 2.36e-6 s with
# only 1.0e-5 kg (0.0012%) added, so a contact term, not an element, set it there;
# total energy 5.49 -> 3.19 J, falling at every frame.
# The paragraph below was measured with snap_angle 0.25 and min_volume_fraction 0.25.
# Measured at Table 1's viscosity (2026-12-18, `nice -n 10 fracture run <this scene>
# --no-render`, 2 cores at load 6 to 8): it breaks in two (52% and 48%) and sheds a
# crumb: 3 fragments, 2 over 1%; 1916 -> 1959 elements; 32,598 steps; 58.2 s; automatic
# step 4.72e-06 s at the start, smallest 4.6e-06 s (0.97 of the first; dt at frame
# ends), no mass added; total energy 5.49 -> 2.79 J, falling at every frame. The camera
# was set for the springier clay at a hundredth of the viscosity (pieces bounced about
# 0.2 m).
# Earlier, at viscosity / 100 with symplectic Euler:
# Measured (fracture run --no-render, 2 cores at load 4 to 7, 2026-12-15): it breaks in
# two halves (52% and 48%) and sheds one chip: 3 fragments; 1916 -> 2014 elements;
# 484,939 steps (a remeshing sliver cut the automatic step from 2.1e-6 to 2.9e-7 s at 12
# ms), 142 s.
# Mass scaling at viscosity / 100 with symplectic Euler (2026-12-18, `nice -n 10
# fracture run <scene> --no-render --frames 3`, the first
# 0.03 s, load 7; today's potential contact law, first step 3.90e-6 s; dt at frame
# ends): on (the default) 14,382 steps, smallest step 1.68e-6 s (0.43 of the first),
# added mass 4.6e-6 of the bowl's; off 16,077 steps, 1.47e-6 s (0.38); 3 fragments both.
# What holds the step below the 1.95e-6 s target is the contact bound at light nodes.
# Across the four at Table 1's viscosity (imex, 2026-12-18): fragments 1, 3, 2, 25 and
# pieces over 1% of the bowl 1, 2, 2, 14 (at viscosity / 100, bench/scene_checks.py:
# fragments 1, 3, 4, 74, pieces 1, 2, 3, 29): the weakest breaks into many pieces, the
# toughest into few.
name: bowl_2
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
    toughness: 39.6
bodies:
  - name: bowl
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [0, 0, 0.106]
    orientation: {axis: [1, 0, 0], angle_deg: 15}
    velocity: [0, 0, -3.5]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.4
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.6, -0.8, 0.45], look_at: [0, 0, 0.08], fov_deg: 40}  # wide: the pieces bounce
  bodies:
    bowl: {color: [0.62, 0.30, 0.16], roughness: 0.5}
