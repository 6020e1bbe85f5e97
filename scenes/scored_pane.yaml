# A scored glass pane (issue 17): a pane on two supports, scored across its width off
# the middle (x = +0.05 m), struck at its centre by a falling steel ball. Unscored it
# would crack under the ball, where the bending is largest; scored, it breaks along the
# score, where the toughness is a third of the rest.
# Material: Table 1's glass elasticity and density (lambda = mu = 1.04e8, rho 2588), but,
# as scenes/glass_slab.yaml and for the same reasons (docs/toughness.md):
# - a strength of 4.5e5 Pa instead of Table 1's toughness 10140 N: glass_slab's 200 N at
#   3 cm elements (`fracture check scenes/glass_slab.yaml`: 4.53e5 Pa), given as a
#   strength so the pane breaks alike at any mesh_size (10140 N at these 1 cm elements
#   would be a strength of about 2e8 Pa, which Table 1's soft glass, E = 2.6e8 Pa, cannot
#   reach without inverting);
# - psi 676 instead of 6760 (glass_slab's: the paper's viscosity cuts the step 3.6x);
# - the score is a weak plane (materials.glass.toughness_field.weak_planes) through the
#   whole thickness, 1.2 cm wide, at 0.3 of the strength.
# Crack fronts (docs/crack_fronts.md; not in the paper): once the pane has a crack, a
# new one needs 1.5x the strength (initiation_factor) while the crack's front grows at
# it, and the nodes a split touched are tested again up to 4 times in the same step
# (regrowth_passes).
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
