# A brick wall in running bond (4 courses of 6 bricks, half bricks at the ends of
# courses 2 and 4) laid in a weaker, softer mortar, fixed to the ground and struck by the
# wrecking ball of wall.yaml (scaled to the smaller wall: a 261 kg steel sphere at 6 m/s).
# Issue 17's bodies of several materials: the body's material is the mortar, each brick
# a box region of brick (app/scene/material_regions.hpp); an element is brick when its
# centroid lies in a brick, so the joints (0.06 m) are under one element (mesh_size
# 0.08) thick and as jagged as the unstructured mesh (the mesh does not follow them).
# Kept short (15 ms, 1804 elements) for the time it had: the cracks of the first 13 ms
# after the ball touches the wall at about 1.7 ms.
# Materials: brick E 0.6 GPa, strength 1 MPa; mortar E 0.2 GPa, strength 0.1 MPa (a
# tenth: a lime mortar against a soft brick), both with the adobe wall's damping time.
# Step: automatic with the viscous stress implicit (method: imex, like wall.yaml).
# Measured 2026-12-18 (load 8 to 12 on 2 shared cores): `nice -n 10 fracture run
# scenes/brick_wall.yaml --outputs png --profile`: 3235 steps, 852 s (72% body-body
# contact, 21% the viscous solve); 2313 splits, 85397 declined by the remesher.
# Crack share, `test_app --gtest_also_run_disabled_tests --gtest_filter=BrickWall.*`
# (tests/app/brick_wall_test.cpp): mortar is 49% of the wall's volume and 55% of the
# crack area (11106 fracture faces, 14.3 m^2): NOT yet the aim. The ball overloads the
# bricks too (largest v+/tau 27.8 near the impact), so the cracks there ignore the
# joints; the joints, under one element thick, are jagged. Untried for lack of time:
# a slower or lighter ball, a tougher brick, joints two elements thick.
name: brick_wall
duration: 0.015
frame_rate: 400
integrator:
  method: imex
  time_step: auto
materials:
  brick:
    youngs_modulus: 6.0e8
    poisson_ratio: 0.2
    phi: 8300               # damping time 5e-5 s, the adobe wall's (wall.yaml)
    psi: 12500
    density: 1900
    strength: 1.0e6
  mortar:
    youngs_modulus: 2.0e8
    poisson_ratio: 0.2
    phi: 2800
    psi: 4200
    density: 1700
    strength: 1.0e5
fracture:
  snap_distance: 0.02
  snap_angle: 0.3
  min_volume_fraction: 0.3
bodies:
  - name: wall
    shape: {type: box, size: [1.2, 0.16, 0.8]}
    mesh_size: 0.08
    material: mortar
    position: [0, 0, 0.4]
    fixed:
      - below: {normal: [0, 0, 1], offset: 0.01}
    regions:
      # course 1
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.50, 0, -0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.30, 0, -0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.10, 0, -0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.10, 0, -0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.30, 0, -0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.50, 0, -0.30]}, material: brick}
      # course 2
      - {shape: {type: box, size: [0.04, 0.2, 0.14], position: [-0.55, 0, -0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.40, 0, -0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.20, 0, -0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.00, 0, -0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.20, 0, -0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.40, 0, -0.10]}, material: brick}
      - {shape: {type: box, size: [0.04, 0.2, 0.14], position: [0.55, 0, -0.10]}, material: brick}
      # course 3
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.50, 0, 0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.30, 0, 0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.10, 0, 0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.10, 0, 0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.30, 0, 0.10]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.50, 0, 0.10]}, material: brick}
      # course 4
      - {shape: {type: box, size: [0.04, 0.2, 0.14], position: [-0.55, 0, 0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.40, 0, 0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [-0.20, 0, 0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.00, 0, 0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.20, 0, 0.30]}, material: brick}
      - {shape: {type: box, size: [0.14, 0.2, 0.14], position: [0.40, 0, 0.30]}, material: brick}
      - {shape: {type: box, size: [0.04, 0.2, 0.14], position: [0.55, 0, 0.30]}, material: brick}
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
  - type: sphere
    name: ball
    radius: 0.2
    motion: dynamic
    density: 7800          # 261 kg
    position: [0.1, -0.285, 0.45]
    velocity: [0, 6, 0]
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [1.4, -2.2, 1.0], look_at: [0, 0, 0.4], up: [0, 0, 1], fov_deg: 40}
