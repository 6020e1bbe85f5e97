# Two rubber blocks: the small one dropped, turned, onto the large one, which is dropped
# onto the ground at the same time (body-body and body-ground contact, with friction).
# Units are SI: metres, seconds, kilograms, pascals.
name: two_blocks
duration: 0.6            # s
frame_rate: 30
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  rubber:
    youngs_modulus: 2.0e6
    poisson_ratio: 0.3
    psi: 2.0             # Pa s: a little viscosity
    density: 1100
bodies:
  - name: base
    shape: {type: box, size: [0.2, 0.2, 0.12]}
    mesh_size: 0.04
    material: rubber
    position: [0, 0, 0.1]
  - name: top
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.035
    material: rubber
    position: [0.03, 0, 0.4]
    orientation: {axis: [1, 1, 0], angle_deg: 25}
    velocity: [0, 0, -1.0]
contact:                 # between the two blocks
  stiffness: auto
  damping: 0.5
  friction: 0.5
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
