# A slab that starts 1.4 mm into the floor (issue 22 item 5). The penalty force of such
# a start is not an impact the step can resolve: the slab gained about 3 kJ and the run
# stopped advising a smaller step, which never helps. It is refused before the first
# step, naming the body, the plane and the depth (app/run/start_overlap.hpp).
duration: 0.002
frame_rate: 2000
materials:
  stiff: {youngs_modulus: 1.0e9, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: slab, shape: {type: box, size: [0.2, 0.2, 0.02]}, mesh_size: 0.02, material: stiff, position: [0, 0, 0.0086]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
