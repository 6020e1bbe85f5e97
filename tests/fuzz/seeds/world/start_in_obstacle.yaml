duration: 0.001
frame_rate: 1000
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: sliver, shape: {type: mesh, path: stability/sliver.node}, material: soft, position: [0, 0, 0.05]}
obstacles:
  - {type: sphere, name: inside, radius: 0.05, position: [0.03, 0.03, 0.05]}
