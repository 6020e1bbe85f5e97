# nu = 0.49: lambda = 16 mu, the dilatational wave 7x the shear wave; the step bound
# follows lambda + 2 mu, so the automatic step stays stable (locking is expected).
duration: 0.05
frame_rate: 100
materials:
  rubber: {youngs_modulus: 1.0e6, poisson_ratio: 0.49, density: 1000}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: rubber, position: [0, 0, 0.051], velocity: [0, 0, -1]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
