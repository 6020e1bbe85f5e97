# Issue 22 item 4: a repeated key inside a body (the first velocity won).
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    velocity: [0, 0, -1]
    material: m
    velocity: [0, 0, -100]
