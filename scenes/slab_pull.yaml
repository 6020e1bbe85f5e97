# A slab clamped at one end and flung away from the clamp: the tension wave from the
# clamp tears it apart across its width (issue 3's end-to-end fracture scene).
name: slab_pull
duration: 0.02
frame_rate: 500
gravity: [0, 0, 0]
materials:
  clay:                  # Table 1 bowls' elasticity, 100x less viscosity, weak
    lambda: 2.65e6
    mu: 3.97e6
    phi: 2.64
    psi: 3.97
    density: 1013
    toughness: 5
bodies:
  - name: slab
    shape: {type: box, size: [0.3, 0.1, 0.02]}
    mesh_size: 0.01
    material: clay
    position: [0.15, 0, 0.1]
    velocity: [4, 0, 0]
    fixed:
      - box: {min: [-1, -1, -1], max: [0.005, 1, 1]}
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.15, -0.45, 0.45], look_at: [0.2, 0, 0.1], fov_deg: 40}
