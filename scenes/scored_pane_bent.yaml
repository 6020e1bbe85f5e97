# A bent score (issue 17, the toughness field's polylines): scenes/scored_pane.yaml's
# glass pane, ball and supports, with the straight weak plane replaced by a score an
# artist would draw, a zigzag polyline of four segments across the pane's width,
# between x = 0.04 and 0.075 m (materials.glass.toughness_field.polylines, at 0.3 of the
# strength), run for 12 ms instead of 20.
# The polyline lies at the pane's mid-plane (z = 0.106 m); the pane is one element
# thick, so its nodes are on the faces 6 mm above and below it: a width of 0.018 m
# (capsules of radius 9 mm) weakens the nodes within sqrt(9^2 - 6^2) = 6.7 mm of the
# line in the pane's plane, a band 1.3 cm wide through the thickness, as the weak
# plane's 1.2 cm in scored_pane.yaml (docs/toughness.md, Polylines).
# Material, crack fronts and mesh as scenes/scored_pane.yaml (see its header).
# Measured 2026-12-23 (`nice -n 5 fracture run scenes/scored_pane_bent.yaml --profile`,
# rendered, 191 s at load 10 to 12): 2221 -> 2505 elements, 11,946 steps; by 2 ms cracks
# along the zigzag (53 fragments, the largest 97%), by 4 ms it is in two pieces of 64%
# and 31% of the pane that are the zigzag's two sides, with shards along the line (105
# fragments, unchanged to 12 ms), total energy 2.57 -> 2.42 J, falling every frame.
# Profile: body-body contact 57%, fracture test 11%, rendering 7%; 240 node splits.
# Splits away from the crushed patch (over two ball radii from the point under the ball)
# in the first 3 ms (tests/end_to_end/scored_pane_bent_test.cpp, which asserts them): 148
# at nodes the polyline weakens and 8 outside its band, all within 0.017 m of the line
# (one element past the band's edge), while the band holds 35 of the 802 nodes (4.4%).
name: scored_pane_bent
duration: 0.012
frame_rate: 500
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  glass:
    lambda: 1.04e8
    mu: 1.04e8
    phi: 0
    psi: 67.6
    density: 2588
    strength: 4.5e5
    toughness_field:
      polylines:
        - points: [[0.075, -0.11, 0.106], [0.045, -0.05, 0.106], [0.065, 0.0, 0.106],
                   [0.04, 0.05, 0.106], [0.06, 0.11, 0.106]]
          width: 0.018
          factor: 0.3
fracture:
  initiation_factor: 1.5
  regrowth_passes: 4
bodies:
  - name: pane
    shape: {type: box, size: [0.3, 0.2, 0.012]}
    mesh_size: 0.015
    material: glass
    position: [0, 0, 0.106]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
  - type: box
    name: support_left
    size: [0.04, 0.3, 0.1]
    position: [-0.13, 0, 0.05]
    friction: 0.5
  - type: box
    name: support_right
    size: [0.04, 0.3, 0.1]
    position: [0.13, 0, 0.05]
    friction: 0.5
  - type: sphere
    name: ball
    radius: 0.02
    motion: dynamic
    density: 7800
    position: [0, 0, 0.1325]
    velocity: [0, 0, -1.5]
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.16, -0.3, 0.42], look_at: [0.02, 0, 0.09], up: [0, 0, 1], fov_deg: 38}
  bodies:
    pane: {color: [0.55, 0.75, 0.8], roughness: 0.2}
