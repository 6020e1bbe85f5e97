# Paper Fig. 11, bowl #3 of four: identical bowls dropped from the same height onto a
# hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 33.1).
# The bowl starts just above the floor moving at 3.5 m/s, as if dropped from 0.62 m.
# Elasticity, density, toughness and viscosity are Table 1's (phi 264, psi 397, since
# 2026-12-18), integrated with `imex` (docs/integrators.md: the viscous stress implicit,
# so it leaves the step bound; symplectic Euler would need a 1.27e-7 s step). Snapping is
# the paper's (5 mm, 0.1 rad: the defaults; min_volume_fraction the default 0.1) since
# 2026-12-18; it had been 0.25 rad and 0.25 to keep remeshing slivers down, which mass
# scaling (docs/integrators.md) now does.
# Since 2026-12-23 the run lasts 1.2 s at 30 frames per second, to rest: the floor has
# the default `restitution: 0.3` and the pieces the default `contact.restitution: 0.3`
# (collide/restitution.hpp, README "Restitution"; not in the paper: a damper on each
# piece's rigid rebound, without which the halves bounced until 1.9 s). Measured
# (2026-12-23, `fracture run <this scene> --profile`, rendered, 2 threads, load 1.2 to
# 1.5): 187 s (3 min 7 s of wall time), 262,919 steps, smallest step 0.97 of the first
# 4.72e-6 s, no mass added; 2 fragments (67.9% and 32.1%), 1916 -> 2028 elements; total
# energy 5.49 -> 0.50 J, falling at every frame; kinetic energy under 1% of its 5.0 J
# peak from 0.87 s, 0.34% at 1.2 s (bench/scene_checks.py's at-rest test): the larger
# half stands on its broken edge, the smaller lies on its side. Profile: viscous solve
# 77%, fracture test 12%, ground 4%, fragment contact 1%, rendering and PNG 2%.
# The paragraphs below predate the restitution damper and were 0.15 s runs.
# Measured with the paper's snapping (`nice -n 10
# fracture run <this scene> --no-render --profile`, load 9 to 14): it breaks in
# two (59.5% and 40.5%): 2 fragments, 2 over 1% of the bowl; 33,805 steps, 117 s; smallest step 0.94 of the first
# 4.72e-6 s; no mass added; total energy 5.49 -> 2.79 J, falling at every frame.
# To rest: a copy with `duration: 2.0` and `frame_rate: 30` (same command, load 4 to 10):
# 452,275 steps, 1352 s, the step never below 0.94 of its first; the two halves bounce
# (kinetic energy 0.88 J at 0.2 s, 1.85 J at 0.4 s as they fall back, 0.42 J at 1 s) and
# lie still from 1.9 s: kinetic energy under 1% of its 5.0 J peak from then on, 0.09%
# (0.0043 J) at 2 s; total energy 5.49 -> 0.467 J, never rising between frames.
# The paragraph below was measured with snap_angle 0.25 and min_volume_fraction 0.25.
# Measured at Table 1's viscosity (2026-12-18, `nice -n 10 fracture run <this scene>
# --no-render`, 2 cores at load 6 to 8): it breaks in two (67% and 33%): 2 fragments;
# 1916 -> 1975 elements; 32,434 steps; 51.5 s; automatic step 4.72e-06 s at the start,
# smallest 4.62e-06 s (0.98 of the first; dt at frame ends), no mass added; total energy
# 5.49 -> 2.74 J, falling at every frame. The camera was set for the springier clay at a
# hundredth of the viscosity (pieces bounced about 0.2 m).
# Earlier, at viscosity / 100 with symplectic Euler:
# Measured under the potential contact law, the default since 2026-12-18 (fracture run
# scenes/bowl_3.yaml, rendered, 32 s at load 2): it breaks in two (43% and 57% of the
# bowl) and two chips fly off: 4 fragments; 2029 elements at the end; 40,269 steps (the
# step is 3.7e-6 s: the contact damping no longer bounds it); total energy falls every
# frame (5.49 J at the start, 3.64 J at 0.03 s, 3.25 J at 0.15 s) while the halves
# still bounce.
# Under the paper's contact law (2026-12-15, --no-render, load 4 to 7): it broke
# into three large pieces (40%, 36%, 24%) and a chip: 4 fragments; 1916 -> 2028
# elements; 87,915 steps, 20 s.
# Across the four at Table 1's viscosity (imex, 2026-12-18): fragments 1, 3, 2, 25 and
# pieces over 1% of the bowl 1, 2, 2, 14 (at viscosity / 100, bench/scene_checks.py:
# fragments 1, 3, 4, 74, pieces 1, 2, 3, 29): the weakest breaks into many pieces, the
# toughest into few.
name: bowl_3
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
