# Paper Fig. 11, bowl #3 of four: identical bowls dropped from the same height onto a
# hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 33.1).
# The bowl starts just above the floor moving at 3.5 m/s, as if dropped from 0.62 m, and
# the run lasts 1.2 s at 30 frames per second (real time), until the pieces lie still.
#
# Table 1's bowl row, unchanged: lambda 2.65e6, mu 3.97e6, phi 264, psi 397, rho 1013,
# tau 33.1 (a force, as the paper's; the strength it means at this mesh_size 0.015 is
# in docs/toughness.md). Snapping is the paper's (5 mm, 0.1 rad: the defaults).
# Not in the paper, each measured (the runs: docs/scenes.md, "bowl_3"):
# - the viscous stress is integrated implicitly (`method: imex`, docs/integrators.md):
#   Table 1's phi and psi then leave the step bound, which with symplectic Euler they
#   hold at 1.27e-7 s, 37x below this step;
# - the floor and the pieces have the default restitution 0.3 (`restitution`,
#   `contact.restitution`; collide/restitution.hpp, README "Restitution"): a damper on a
#   piece's rigid rebound, without which bowl_3's halves bounced until 1.9 s.
# The four bowls end in 1, 2, 4 and 17 fragments (2026-12-25, since friction's shared
# cap; 1, 1, 1 and 22 before it): rising strictly as in the paper. Pieces over 1% of the
# bowl: 1, 2, 2, 11, not strictly (bowl #3's other two are crumbs). Bowl #2 and #3 sit
# near their breaking threshold (bowl #3 broke in two or stayed whole under steps 0.5%
# apart on 2026-12-24: docs/scenes.md, "bowl_3"), so their counts are not converged.
# Measured (2026-12-25, after friction's stick cap came to be shared over the patches at
# a node, docs/contact.md "Friction"; it changes every run with friction; `python3
# bench/scene_benchmark.py ... --no-render --keep DIR --jobs 1 --threads 1`, one scene
# at a time beside the glass's run, load 2; the frames drawn afterwards from its PLYs by
# `fracture render`, the README sheet): 244,690 steps (245,164 before), 83 s; it breaks
# in two at the first impact (52.8 and 47.2% of the bowl, and 2 crumbs: 4 fragments;
# 1916 -> 2048 elements; it stayed whole before, a strip holding its two sides); the
# halves bounce and lie still: kinetic energy under 1% of its 5.0 J peak from 1.07 s,
# 0.20% at 1.2 s (0.23% before); total energy 5.49 -> 0.52 J, falling at every frame;
# 1.35 conjugate-gradient iterations a step (1.64). Profile (shares of the stage time):
# viscous solve 51%, fracture test 24%, ground 9%, fragment contact 5%, the step bound
# 5%. This toughness sits at the bowl's threshold (docs/scenes.md, "bowl_3"), so its
# count is not a converged result.
# Earlier runs and settings: docs/scenes.md, "bowl_3".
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
