# By hand: 1e300 steps of 1e-300 s never end (and their count overflowed llround in check).
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
integrator: {time_step: 1e-300}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
