duration: 0.001
frame_rate: 1000
integrator: {method: imex}
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000, phi: 1, psi: 1}
bodies:
  - {name: a, shape: {type: mesh, path: stability/sliver.node}, material: soft, position: [0, 0, 0.01]}
  - {name: b, shape: {type: mesh, path: stability/sliver.node}, material: soft, position: [0.01, 0.01, 0.2], velocity: [0, 0, -3]}
obstacles:
  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], stiffness: auto, damping: 0.5}
contact: {law: paper, friction: 0.2, margin: auto, self: always, method: node_penetration}
