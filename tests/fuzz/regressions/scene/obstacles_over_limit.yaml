# Issue 22 item 10: the bound from limits.max_obstacles.
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
limits: {max_obstacles: 2}
obstacles:
  - {type: plane, normal: [0, 0, 1], offset: 0}
  - {type: plane, normal: [0, 0, 1], offset: -1}
  - {type: plane, normal: [0, 0, 1], offset: -2}
