# Issue 22's hard impact: a soft-plastic block (E = 0.1 GPa, c = 370 m/s) at 200 m/s,
# Mach 0.54 of the material (at E = 1 GPa, Mach 0.16, it runs to its end under either law).
# Under the default St. Venant-Kirchhoff law the corner elements are crushed flat over
# many steps and invert; the monitor names the material collapse and advises
# model: stable_neo_hookean, with which the run completes (tests/end_to_end/stability_suite_test.cpp).
duration: 0.0003
frame_rate: 10000
materials:
  stiff: {youngs_modulus: 1.0e8, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: stiff, position: [0, 0, 0.051], velocity: [0, 0, -200]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
