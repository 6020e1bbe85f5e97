# Issue 22 item 3: gmsh ignored mesh_size 1e-12 and the run went on with 24 elements.
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [1, 1, 1]}
    mesh_size: 1e-12
    material: m
