# Issue 22 item 13: the name is the folder out/<name>; a backslash is a separator elsewhere.
name: "a\\b"
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
