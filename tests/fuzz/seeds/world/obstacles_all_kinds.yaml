duration: 0.001
frame_rate: 1000
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000, toughness: 5}
bodies:
  - {name: sliver, shape: {type: mesh, path: stability/sliver.node}, material: soft, position: [0, 0, 0.05], velocity: [0, 0, -1]}
obstacles:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], friction: 0.3}
  - {type: box, name: block, size: [0.05, 0.05, 0.05], position: [0.3, 0, 0.025]}
  - {type: sphere, name: ball, radius: 0.02, motion: dynamic, density: 7800, position: [0.03, 0.03, 0.2], velocity: [0, 0, -2]}
  - {type: box, name: slider, size: [0.02, 0.02, 0.02], motion: linear, position: [-0.3, 0, 0.2], velocity: [1, 0, 0]}
  - {type: sphere, name: swing, radius: 0.03, motion: pendulum, pivot: [0, -0.5, 0.6], length: 0.5, angle_deg: 30, swing_direction: [0, 1, 0]}
  - {type: box, name: crate, size: [0.04, 0.04, 0.04], motion: dynamic, mass: 0.5, position: [0.3, 0, 0.2], angular_velocity: [0, 3, 0]}
