# Toughness near zero (1e-6 N): every loaded node fails, and the mesh grows each step;
# the limits budget stops the run (exit 5) naming the cause before it costs minutes.
duration: 0.002
frame_rate: 1000
materials:
  chalk: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000, toughness: 1.0e-6}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: chalk, position: [0, 0, 0.051], velocity: [0, 0, -1]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
limits: {max_elements: 2000, max_nodes: 2000}
