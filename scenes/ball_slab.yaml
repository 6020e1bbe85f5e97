# A steel ball (a dynamic rigid body) dropped onto a soft slab lying on the ground.
name: ball_slab
duration: 0.4            # s
frame_rate: 30
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  foam:
    youngs_modulus: 5.0e6
    poisson_ratio: 0.25
    psi: 2.0
    density: 900
bodies:
  - name: slab
    shape: {type: box, size: [0.6, 0.6, 0.06]}
    mesh_size: 0.03       # 0.04 leaves a sliver in the 6 cm slab (a 5e-9 s step)
    material: foam
    position: [0, 0, 0.031]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.4
  - type: sphere
    name: ball
    radius: 0.08
    motion: dynamic
    density: 7800        # 16.7 kg
    position: [0.02, 0, 0.2]
    velocity: [0, 0, -3]
    friction: 0.4
    restitution: 1       # off: against the soft foam the default 0.3 keeps the ball on the slab (docs/contact.md)
