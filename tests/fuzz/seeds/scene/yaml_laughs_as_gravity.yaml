materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
g0: &g0 [1, 2, 3]
g1: &g1 [*g0, *g0, *g0]
g2: &g2 [*g1, *g1, *g1]
gravity: *g2
