# A 10 m object (mesh 5 m) dropped 0.1 m: large steps, gravity-scale energies.
duration: 0.5
frame_rate: 10
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: rock, shape: {type: box, size: [10, 10, 10]}, mesh_size: 5, material: soft, position: [0, 0, 5.1]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
