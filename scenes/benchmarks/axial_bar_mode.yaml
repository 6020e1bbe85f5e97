# Benchmark 1 for time-convergence studies: the axial bar started in the mesh's own first
# axial mode (a dense eigen-solve, so coarse meshes only: at most 1000 free nodes). No
# other mode is excited, so frequency differences between steps are the integrator's.
# Exact: c / (4 L), c = sqrt(E / rho).
# nu = 0 makes the 3D bar a 1D one (no lateral inertia): the only errors are the
# mesh's (lumped linear elements: -(k h)^2 / 24) and the integrator's.
name: axial_bar_mode
duration: 1            # unused: the measure runs `periods` expected periods
gravity: [0, 0, 0]
integrator: {method: symplectic_euler, time_step: auto}
materials:
  soft:
    youngs_modulus: 1.0e6
    poisson_ratio: 0
    density: 1000
bodies:
  - name: bar
    shape: {type: box, size: [1.0, 0.1, 0.1]}   # L = 1 m along x, from x = 0
    mesh_size: 0.1
    material: soft
    position: [0.5, 0, 0]
    fixed:
      - below: {normal: [1, 0, 0], offset: 1.0e-6}   # the clamped end x = 0
measure:
  type: axial_frequency    # exact: c / (4 L) = 7.9057 Hz
  amplitude: 1.0e-4        # m at the tip
  periods: 10
  mode: discrete           # the discrete first axial mode (see above)
