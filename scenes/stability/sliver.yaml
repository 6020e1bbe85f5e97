# Near-degenerate input: sliver.node/.ele holds a regular tetrahedron and a flat
# 0.2 mm cap under it. Its element frequency bound is about 500x the regular one's,
# so the automatic step shrinks accordingly and the run stays stable.
duration: 0.002
frame_rate: 1000
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.3, density: 1000}
bodies:
  - {name: sliver, shape: {type: mesh, path: sliver.node}, material: soft, position: [0, 0, 0.01]}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
