# Issue 22 item 5: a body starting inside a rigid box (here turned 45 degrees about z,
# so only the turned box holds the sliver's corner node at (0.1, 0, 0.05)) was accepted.
duration: 0.001
frame_rate: 1000
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: sliver, shape: {type: mesh, path: stability/sliver.node}, material: soft, position: [0, 0, 0.05]}
obstacles:
  - type: box
    name: turned
    size: [0.05, 0.05, 0.05]
    position: [0.07, 0, 0.05]
    orientation: {axis: [0, 0, 1], angle_deg: 45}
