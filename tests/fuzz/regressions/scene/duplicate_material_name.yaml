# Issue 22 item 4: two materials of one name (the first one won).
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
  m: {lambda: 1.0e9, mu: 1.0e9, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
