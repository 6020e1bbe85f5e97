# A scored glass pane (issue 17): a pane on two supports, scored across its width off
# the middle (x = +0.05 m), struck at its centre by a falling steel ball. Unscored, the
# blow cracks it only under the ball in the first 4 ms (a crushed patch and two radial
# splits at x = -0.002 m; tests/end_to_end/scored_pane_test.cpp); scored, it breaks along the
# score, where the strength is 0.3 of the rest.
# Material: Table 1's glass elasticity and density (lambda = mu = 1.04e8, rho 2588), but,
# as scenes/glass_slab.yaml and for the same reasons (docs/toughness.md):
# - a strength of 4.5e5 Pa instead of Table 1's toughness 10140 N: glass_slab's 200 N at
#   3 cm elements (`fracture check scenes/glass_slab.yaml`: 4.53e5 Pa), given as a
#   strength so the pane breaks alike at any mesh_size (10140 N at these 1.5 cm elements
#   would be a strength of about 1e8 Pa, which Table 1's soft glass, E = 2.6e8 Pa, cannot
#   reach without inverting);
# - psi 67.6 instead of 6760 (a hundredth, as the bowls; 676 would set the step to
#   2.6e-7 s against 1.3e-6 s, `fracture check`);
# - the score is a weak plane (materials.glass.toughness_field.weak_planes) through the
#   whole thickness, 1.2 cm wide, at 0.3 of the strength.
# Crack fronts (docs/crack_fronts.md; not in the paper): once the pane has a crack, a
# new one needs 1.5x the strength (initiation_factor) while the crack's front grows at
# it, and the nodes a split touched are tested again up to 4 times in the same step
# (regrowth_passes). Without them (the paper's rule) it also breaks along the score
# first, but a second crack then splits the larger piece (docs/crack_fronts.md).
# Measured 2026-12-18 (`fracture run scenes/scored_pane.yaml`, load 12 to 17): 2221 ->
# 2539 elements, 19,423 steps, a crushed patch under the ball, then the crack along the
# score: pieces of 32% and 62% of the pane and shards along the line (113 fragments),
# total energy 2.57 -> 2.43 J, falling every frame. The mesh_size is 0.015 (one element
# through the thickness): at 0.01 and 0.012 gmsh made slivers with a stable step of
# 2e-11 and 5e-10 s (`fracture check`).
name: scored_pane
duration: 0.02
frame_rate: 500
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  glass:
    lambda: 1.04e8
    mu: 1.04e8
    phi: 0
    psi: 67.6
    density: 2588
    strength: 4.5e5
    toughness_field:
      weak_planes:
        - {point: [0.05, 0, 0], normal: [1, 0, 0], width: 0.012, factor: 0.3}
fracture:
  initiation_factor: 1.5
  regrowth_passes: 4
bodies:
  - name: pane
    shape: {type: box, size: [0.3, 0.2, 0.012]}
    mesh_size: 0.015
    material: glass
    position: [0, 0, 0.106]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
  - type: box
    name: support_left
    size: [0.04, 0.3, 0.1]
    position: [-0.13, 0, 0.05]
    friction: 0.5
  - type: box
    name: support_right
    size: [0.04, 0.3, 0.1]
    position: [0.13, 0, 0.05]
    friction: 0.5
  - type: sphere
    name: ball
    radius: 0.02
    motion: dynamic
    density: 7800
    position: [0, 0, 0.1325]
    velocity: [0, 0, -1.5]
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.16, -0.3, 0.42], look_at: [0.02, 0, 0.09], up: [0, 0, 1], fov_deg: 38}
  bodies:
    pane: {color: [0.55, 0.75, 0.8], roughness: 0.2}
