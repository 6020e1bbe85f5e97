# Variant of bowl_3.yaml with a toughness that does not depend on the mesh: the same
# bowl, Table 1's bowl #3 tau 33.1 N given as the tensile strength it means at this
# scene's mesh_size 0.015 (tau / median node cross-section 1.074e-4 m^2 = 3.081e5 Pa,
# docs/toughness.md). At mesh_size 0.015 each node's threshold is sigma_c A_n (median
# 33.1 N); on a finer mesh the thresholds shrink with the nodes' cross-sections, so the
# clay stays as strong, where bowl_3.yaml's fixed 33.1 N gets tougher.
# Everything else, departures from Table 1 included, is bowl_3.yaml's:
#   Paper Fig. 11, bowl #3 of four: identical bowls dropped from the same height onto a
#   hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 33.1).
#   The bowl starts just above the floor moving at 3.5 m/s, as if dropped from 0.62 m.
#   Elasticity, density and toughness are Table 1's; viscosity is 100x less than Table 1's
#   (phi 264, psi 397 limit the explicit step to ~1e-7 s), as in bowl_and_box; snapping
#   angle 0.25 rad (paper 0.1) and min_volume_fraction 0.25 keep remeshing slivers down.
# Measured to 0.08 s (fracture run --no-render --frames 8, 2026-12-18, load 14 to 20):
# 26 fragments, 2 pieces over 1% (50%, 49%), crack area 0.0347 m^2, 1916 -> 2043
# elements, where bowl_3.yaml gives 4 fragments, 3 pieces (40%, 36%, 24%), 0.0290 m^2:
# the median node gets 33.1 N, but a node with a smaller cross-section a lower threshold
# (10.2 to 53.9 N, fracture check), so more crumbs break off.
# Mesh convergence (bench/scene_checks.py --convergence scenes/bowl_3.yaml --frames 8):
# at mesh_size 0.0107 and 0.0075 this strength gives 6 and 2 pieces over 1%, crack area
# 0.0732 and 0.0555 m^2 (24% apart); bowl_3.yaml's 33.1 N does not break the bowl at
# either. Details: docs/toughness.md.
name: bowl_3_strength
duration: 0.15
frame_rate: 100
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  clay:
    lambda: 2.65e6
    mu: 3.97e6
    phi: 2.64               # Table 1: 264
    psi: 3.97               # Table 1: 397
    density: 1013
    strength: 3.081e5       # Pa; Table 1's 33.1 N at mesh_size 0.015 (docs/toughness.md)
fracture:
  snap_angle: 0.25          # rad (default 0.1): fewer slivers from remeshing
  min_volume_fraction: 0.25
bodies:
  - name: bowl
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [0, 0, 0.106]
    orientation: {axis: [1, 0, 0], angle_deg: 15}
    velocity: [0, 0, -3.5]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.4
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.6, -0.8, 0.45], look_at: [0, 0, 0.08], fov_deg: 40}  # wide: the pieces bounce
  bodies:
    bowl: {color: [0.62, 0.30, 0.16], roughness: 0.5}
