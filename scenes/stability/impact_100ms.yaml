# A 100 m/s impact on the ground plane (a stiff block, E = 1 GPa, c = 1.2 km/s: the
# impact is at Mach 0.08 of the material).
duration: 0.002
frame_rate: 2000
materials:
  stiff: {youngs_modulus: 1.0e9, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: stiff, position: [0, 0, 0.06], velocity: [0, 0, -100]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
