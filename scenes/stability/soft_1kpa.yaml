# Issue 22's soft cube: E = 1 kPa (c = 1 m/s) under gravity, resting on the ground. Its
# own weight (rho g h = 980 Pa) is about E, so St. Venant-Kirchhoff, which stops
# resisting when strongly compressed, lets it collapse and invert; the monitor names the
# material collapse and advises model: stable_neo_hookean, with which it sags and holds.
duration: 0.1
frame_rate: 20
gravity: [0, 0, -9.81]
materials:
  soft: {youngs_modulus: 1.0e3, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: cube, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: soft, position: [0, 0, 0.0501]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
