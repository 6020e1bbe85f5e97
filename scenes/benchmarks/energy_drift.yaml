# Benchmark 4: energy drift with no damping over 1e5 steps. A free block (no gravity,
# no contact) released from a 0.1% uniform stretch vibrates; the exact answer is no
# drift at all. Symplectic Euler is read through its conserved (shadow) energy;
# forward Euler and Taylor have no stable step without damping and refuse to start.
name: energy_drift
duration: 1
gravity: [0, 0, 0]
integrator: {method: symplectic_euler, time_step: auto}
materials:
  soft:
    youngs_modulus: 1.0e6
    poisson_ratio: 0.3
    density: 1000
bodies:
  - name: block
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: soft
measure:
  type: energy_drift
  steps: 100000
  stretch: 1.0e-3
