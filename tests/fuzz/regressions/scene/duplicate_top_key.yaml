# Issue 22 item 4: yaml-cpp keeps the first of a repeated key silently (duration 0.01).
duration: 0.01
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
duration: 5
