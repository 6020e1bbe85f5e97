# Issue 22 item 4: a repeated key inside a material (the first density won).
materials:
  m:
    lambda: 1.0e6
    mu: 1.0e6
    density: 1000
    density: 3000
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
