# Benchmark 2: cantilever under its own weight. Euler-Bernoulli: static tip deflection
# w = q L^4 / (8 E I) = 1.5 rho g L^4 / (E h^2) = 14.7 mm, first bending frequency
# (1.8751^2 / 2 pi L^2) sqrt(E h^2 / 12 rho) = 5.10 Hz. Gravity is switched on at t = 0,
# so the tip swings about the static deflection: its mean over whole periods is the
# static answer, its crossings give the frequency. L / h = 10 keeps shear (Timoshenko)
# corrections near 1%; linear tets lock in bending, so the answer depends strongly
# on the elements through the thickness h. Measured (fracture study --mesh-sizes),
# deflection / frequency error against Euler-Bernoulli:
#   elements through h    gmsh              structured (--structured)
#   2 (mesh 0.05)         -43% / +32%       -42% / +30%
#   4 (mesh 0.025)        -15% / +8.5%      -16% / +9.5%
#   6 (mesh 0.0167)       -7.0% / +3.6%
#   8 (mesh 0.0125)                         -4.4% / +2.2%
# so 5% needs about 8 elements through the thickness (6 for the frequency). The
# reference setting is mesh_size 0.025 (6 s on one core), the test's bound above that.
name: cantilever
duration: 1
gravity: [0, 0, -9.81]
integrator: {method: symplectic_euler, time_step: auto}
materials:
  stiff:
    youngs_modulus: 1.0e8
    poisson_ratio: 0
    density: 1000
bodies:
  - name: beam
    shape: {type: box, size: [1.0, 0.1, 0.1]}
    mesh_size: 0.025
    material: stiff
    position: [0.5, 0, 0]
    fixed:
      - below: {normal: [1, 0, 0], offset: 1.0e-6}
measure:
  type: cantilever
  periods: 3
