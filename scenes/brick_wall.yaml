# A brick wall in running bond (4 courses of 6 bricks, a half and a part brick at the
# ends of courses 2 and 4) laid in a weaker, softer mortar, fixed to the ground and
# struck by the wrecking ball of wall.yaml (scaled to the smaller wall: a 261 kg steel
# sphere at 6 m/s). Issue 17's bodies of several materials: the body's material is the
# mortar, each brick a box region of brick (app/scene/material_regions.hpp).
# Meshed on a grid (`mesher: structured`, cubes of 0.05 m, six tets each: 6912
# elements): bricks 0.15 m and joints 0.05 m are whole cubes, so every brick/mortar
# interface is made of element faces and each joint is one element thick. (The earlier
# unstructured mesh, 0.08 m and 1804 elements, left bricks as jagged patches of
# elements: README, frame 0 of that mesh.)
# Kept short (15 ms) for the time it had: the cracks of the first 13 ms after the ball
# touches the wall at about 1.7 ms.
# Materials: brick E 0.6 GPa, strength 1 MPa; mortar E 0.2 GPa, strength 0.1 MPa (a
# tenth: a lime mortar against a soft brick), both with the adobe wall's damping time.
# Step: automatic with the viscous stress implicit (method: imex, like wall.yaml).
# Measured 2026-12-18 (load 3 to 14 on 2 shared cores): `nice -n 5 fracture run
# scenes/brick_wall.yaml --profile`: 3805 steps, 1818 s (68% body-body contact, 24% the
# viscous solve, 3.5% the fracture test); 4421 splits, 262561 declined by the remesher.
# Crack share, `test_end_to_end --gtest_also_run_disabled_tests --gtest_filter=BrickWall.*`
# (tests/end_to_end/brick_wall_test.cpp; 1737 s): mortar is 44% of the wall's volume; of the
# crack area (18556 fracture faces, 15.7 m^2) 66% runs along the joints (face not inside
# a brick) and 60% is on mortar elements. The unstructured 0.08 m mesh gave 55% on
# mortar elements for 49% of the volume. The frames show the cracks outlining the
# bricks around the impact; the struck bricks also crack across (largest v+/tau 35.5:
# the ball overloads them). A copy with the ball at 3 m/s (792 s) cracks less, mostly
# around the struck brick (not measured for its share).
# The camera looks at the back of the wall, where the ball pushes the bricks out.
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
    shape: {type: box, size: [1.2, 0.15, 0.8]}
    mesh_size: 0.05
    mesher: structured
    material: mortar
    position: [0, 0, 0.4]
    fixed:
      - below: {normal: [0, 0, 1], offset: 0.01}
    regions:
      # course 1
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.525, 0, -0.275]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.325, 0, -0.275]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.125, 0, -0.275]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.075, 0, -0.275]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.275, 0, -0.275]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.475, 0, -0.275]}, material: brick}
      # course 2
      - {shape: {type: box, size: [0.05, 0.2, 0.15], position: [-0.575, 0, -0.075]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.425, 0, -0.075]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.225, 0, -0.075]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.025, 0, -0.075]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.175, 0, -0.075]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.375, 0, -0.075]}, material: brick}
      - {shape: {type: box, size: [0.10, 0.2, 0.15], position: [0.550, 0, -0.075]}, material: brick}
      # course 3
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.525, 0, 0.125]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.325, 0, 0.125]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.125, 0, 0.125]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.075, 0, 0.125]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.275, 0, 0.125]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.475, 0, 0.125]}, material: brick}
      # course 4
      - {shape: {type: box, size: [0.05, 0.2, 0.15], position: [-0.575, 0, 0.325]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.425, 0, 0.325]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.225, 0, 0.325]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.025, 0, 0.325]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.175, 0, 0.325]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.375, 0, 0.325]}, material: brick}
      - {shape: {type: box, size: [0.10, 0.2, 0.15], position: [0.550, 0, 0.325]}, material: brick}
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
    position: [0.1, -0.28, 0.45]
    velocity: [0, 6, 0]
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.8, 1.5, 0.8], look_at: [0.05, 0, 0.4], up: [0, 0, 1], fov_deg: 40}
