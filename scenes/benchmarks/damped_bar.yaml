# The axial bar with viscosity, so forward Euler and Taylor have a stable step
# (stability-bound measurements). Damping time psi / mu = 2e-4 s gives the first mode a
# damping ratio of 0.5%, which moves its frequency by 1e-5 relative: still c / (4 L).
name: damped_bar
duration: 1
gravity: [0, 0, 0]
integrator: {method: symplectic_euler, time_step: auto}
materials:
  soft:
    youngs_modulus: 1.0e6
    poisson_ratio: 0
    psi: 100
    density: 1000
bodies:
  - name: bar
    shape: {type: box, size: [1.0, 0.1, 0.1]}
    mesh_size: 0.05
    material: soft
    position: [0.5, 0, 0]
    fixed:
      - below: {normal: [1, 0, 0], offset: 1.0e-6}
measure:
  type: axial_frequency
  amplitude: 1.0e-4
  periods: 3
