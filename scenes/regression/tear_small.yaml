# CI regression scene (tests/end_to_end/scene_regression_test.cpp): a small, short version of
# slab_pull. A slab clamped at its left end and flung to the right tears off at the
# clamp within 10 ms. Its fragment count, final state hash and last frame are recorded;
# a change to any of them is a change of behaviour to look at, not noise.
name: tear_small
duration: 0.012
frame_rate: 500
gravity: [0, 0, 0]
materials:
  clay:                  # as slab_pull: Table 1 bowls' elasticity, 100x less viscosity, weak
    lambda: 2.65e6
    mu: 3.97e6
    phi: 2.64
    psi: 3.97
    density: 1013
    toughness: 5
bodies:
  - name: slab
    shape: {type: box, size: [0.2, 0.06, 0.02]}
    mesh_size: 0.015
    material: clay
    position: [0.1, 0, 0.1]
    velocity: [6, 0, 0]
    fixed:
      - box: {min: [-1, -1, -1], max: [0.005, 1, 1]}
render:
  resolution: [192, 108]
  spp: 2
  camera: {position: [0.1, -0.3, 0.3], look_at: [0.12, 0, 0.1], fov_deg: 40}
