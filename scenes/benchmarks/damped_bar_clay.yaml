# The axial bar of damped_bar.yaml in Table 1's bowl clay at its full viscosity
# (lambda 2.65e6, mu 3.97e6, phi 264, psi 397, rho 1013: damping time 1e-4 s). The
# first mode (c / (4 L) = 24 Hz for E = 9.5e6) has a damping ratio of 0.8%, which moves
# its frequency by 3e-5 relative: still c / (4 L). The stiffest modes of the 5 cm mesh
# are overdamped, so symplectic Euler's automatic step is cut by the viscosity while
# imex's is not (docs/integrators.md); the accuracy study compares them at equal cost.
name: damped_bar_clay
duration: 1
gravity: [0, 0, 0]
integrator: {method: symplectic_euler, time_step: auto}
materials:
  clay:
    lambda: 2.65e6
    mu: 3.97e6
    phi: 264
    psi: 397
    density: 1013
bodies:
  - name: bar
    shape: {type: box, size: [1.0, 0.1, 0.1]}
    mesh_size: 0.05
    material: clay
    position: [0.5, 0, 0]
    fixed:
      - below: {normal: [1, 0, 0], offset: 1.0e-6}
measure:
  type: axial_frequency
  amplitude: 1.0e-4
  periods: 3
