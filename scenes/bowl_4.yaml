# Paper Fig. 11, bowl #4 of four: identical bowls dropped from the same height onto a
# hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 13.2).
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
# threads, load 3 to 5 beside a CI build): 733 s, 564,818 steps (the step falls to 0.45
# of its first 4.72e-6 s after remeshing), no mass added; it shatters: 20 fragments, 13
# over 1% of the bowl, 1916 -> 2545 elements; the pieces scatter and lie still: kinetic
# energy under 1% of its 5.0 J peak from 0.9 s, 0.17% at 1.2 s; total energy 5.49 ->
# 0.15 J, falling at every frame. The paragraphs below are 0.15 s runs.
# Measured with the paper's snapping (`nice -n 10
# fracture run <this scene> --no-render --profile`, load 9 to 14): 22 fragments,
# 12 over 1% of the bowl (the largest 16.7, 14.3, 11.9, 11.4, 10.7%); 33,993 steps, 159 s; smallest step 0.93 of the first
# 4.72e-6 s; no mass added; total energy 5.49 -> 1.21 J, falling at every frame.
# The paragraph below was measured with snap_angle 0.25 and min_volume_fraction 0.25.
# Measured at Table 1's viscosity (2026-12-18, `nice -n 10 fracture run <this scene>
# --no-render`, 2 cores at load 6 to 8): it shatters: 25 fragments, 14 over 1% (the
# largest 14.1, 13.6, 13.2%); 1916 -> 2240 elements; 33,009 steps; 106 s; automatic step
# 4.72e-06 s at the start, smallest 4.54e-06 s (0.96 of the first; dt at frame ends), no
# mass added; total energy 5.49 -> 1.38 J, falling at every frame. The camera was set
# for the springier clay at a hundredth of the viscosity (pieces bounced about 0.2 m).
# Earlier, at viscosity / 100 with symplectic Euler:
# Measured (fracture run --no-render, 2 cores at load 4 to 7, 2026-12-15): it shatters:
# 74 fragments, 29 of them over 1% of the bowl (the largest 9.5%); 1916 -> 2606
# elements; 160,220 steps (9.2e-7 s after the first splits), 203 s.
# Across the four at Table 1's viscosity (imex, 2026-12-18): fragments 1, 3, 2, 25 and
# pieces over 1% of the bowl 1, 2, 2, 14 (at viscosity / 100, bench/scene_checks.py:
# fragments 1, 3, 4, 74, pieces 1, 2, 3, 29): the weakest breaks into many pieces, the
# toughest into few.
name: bowl_4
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
    toughness: 13.2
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
