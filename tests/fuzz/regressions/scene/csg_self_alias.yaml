materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: &s {type: union, shapes: [*s, *s]}
    mesh_size: 0.05
    material: m
