# A bowl and a box dropped onto the ground (the foundation's end-to-end scene).
# Units are SI: metres, seconds, kilograms, pascals.
name: bowl_and_box
duration: 0.5            # s
frame_rate: 30           # frames per second
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  clay:                  # Table 1, bowls (unbreakable here: no toughness)
    lambda: 2.65e6
    mu: 3.97e6
    phi: 2.64             # Table 1 has 264 and 397: with them the viscous step
                          # limit is ~1e-7 s (see README); here 100x less damping
    psi: 3.97
    density: 1013
bodies:
  - name: bowl
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [0, 0, 0.35]
    orientation: {axis: [1, 0, 0], angle_deg: 20}
  - name: box
    shape: {type: box, size: [0.08, 0.08, 0.08]}
    mesh_size: 0.02
    material: clay
    position: [0.25, 0, 0.2]
    angular_velocity: [0, 3, 0]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
render:
  resolution: [960, 540]
  spp: 8
  bodies:
    bowl: {color: [0.62, 0.30, 0.16], roughness: 0.5}
    box: {color: [0.20, 0.32, 0.55], roughness: 0.6}
