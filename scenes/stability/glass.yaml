# Real glass stiffness: E = 70 GPa, nu = 0.22, rho = 2500 (c = 5.5 km/s). A 10 cm
# block dropped 1 cm onto the ground: the automatic step (about 1 us) keeps it stable.
duration: 0.003
frame_rate: 1000
materials:
  glass: {youngs_modulus: 70.0e9, poisson_ratio: 0.22, density: 2500}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: glass, position: [0, 0, 0.051], velocity: [0, 0, -0.5]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
