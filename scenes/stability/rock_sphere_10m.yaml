# Issue 22's large rock: a 10 m granite-like sphere (E = 50 GPa, rho = 2700, c = 4.7 km/s)
# landing at 1.4 m/s on a point contact at t = 0.07 s. The issue saw such a sphere invert; with these
# constants it runs to its end under St. Venant-Kirchhoff and under stable_neo_hookean
# alike (also at 20 m/s, and with E = 1 MPa), so the suite checks that both run.
duration: 0.12
frame_rate: 25
gravity: [0, 0, -9.81]
materials:
  rock: {youngs_modulus: 50.0e9, poisson_ratio: 0.25, density: 2700}
bodies:
  - {name: rock, shape: {type: sphere, radius: 5}, mesh_size: 2.5, material: rock, position: [0, 0, 5.1], velocity: [0, 0, -1.4]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
