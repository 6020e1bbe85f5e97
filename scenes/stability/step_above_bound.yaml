# A requested step 12x above the stable bound (2.5e-5 s on this mesh): the monitor must
# stop the run, naming the cause and a step that works.
duration: 0.1
frame_rate: 100
integrator: {method: symplectic_euler, time_step: 3.0e-4}
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: block, shape: {type: box, size: [0.1, 0.1, 0.1]}, mesh_size: 0.05, material: soft, position: [0, 0, 0.051], velocity: [0, 0, -1]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
