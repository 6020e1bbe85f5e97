# Issue 22 item 14: 1.7e308 was printed as a 309-digit number.
materials:
  m: {youngs_modulus: 1.0e6, poisson_ratio: 1.7e308, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
