# Heavy viscosity: psi / mu = 0.026 s, 100x the elastic step, so the damping term sets
# the step (symplectic Euler: about 2 / (w_max^2 tau)). The method is named: the default,
# auto, would take imex here (a 798x larger bound, `fracture check`), and this case is
# the explicit step at its damping limit.
duration: 0.005
frame_rate: 1000
integrator: {method: symplectic_euler}
materials:
  goo: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, phi: 5000, psi: 10000, density: 1000}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: goo, position: [0, 0, 0.051], velocity: [0, 0, -1]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
