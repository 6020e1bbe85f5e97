# A 1 mm object (mesh 0.5 mm): the step scales with the element size (about 0.1 us).
duration: 0.0005
frame_rate: 10000
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: bead, shape: {type: box, size: [0.001, 0.001, 0.001]}, mesh_size: 0.0005, material: soft, position: [0, 0, 0.00051], velocity: [0, 0, -0.1]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
