# No damping anywhere (material phi = psi = 0, ground damping 0) with taylor2.
duration: 0.05
frame_rate: 100
integrator: {method: taylor2}
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: soft, position: [0, 0, 0.051], velocity: [0, 0, -1]}
obstacles:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], damping: 0}
