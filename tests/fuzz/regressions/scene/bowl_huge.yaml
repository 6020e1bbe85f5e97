# Issue 22 item 14: the radius 1.6e308 in the message, short.
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: bowl, radius: 1.6e308, thickness: 1.7e308}
    mesh_size: 0.05
    material: m
