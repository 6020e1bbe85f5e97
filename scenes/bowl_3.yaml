# Paper Fig. 11, bowl #3 of four: identical bowls dropped from the same height onto a
# hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 33.1).
# The bowl starts just above the floor moving at 3.5 m/s, as if dropped from 0.62 m.
# Elasticity and density are Table 1's; viscosity is 100x less than Table 1's
# (phi 264, psi 397 limit the explicit step to ~1e-7 s), as in bowl_and_box.
#
# STATUS (draft, measured 2026-12-14 on the loaded 2-core machine, --no-render):
#  - bowl_1 (52.9): bounces without a crack in 0.06 s (15 s of computation).
#  - bowl_4 (13.2): 1,009 node splits, most in the first 15 ms, elements 1,916 -> 3,419, but
#    still one fragment at 0.06 s: the cracks do not run through; the step falls from
#    2.95e-6 to 2.9e-7 s (slivers from remeshing): 193,655 steps, 11 min wall (4.6 min CPU, load 8).
#  - bowl_2 (39.6): 29 splits, one fragment at 0.06 s (36,317 steps, 33 s wall).
#  - bowl_3 (33.1): 69 splits, one fragment at 0.06 s (37,572 steps, 48 s wall).
#  Splits rise as toughness falls (0, 29, 69, 1,009), but the paper's effect (the
#  weakest in many pieces, the toughest in few) is NOT
#  reproduced yet with these values; see issue 6's note.
name: bowl_3
duration: 0.06
frame_rate: 200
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
    toughness: 33.1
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
  camera: {position: [0.35, -0.45, 0.3], look_at: [0, 0, 0.04], fov_deg: 40}
  bodies:
    bowl: {color: [0.62, 0.30, 0.16], roughness: 0.5}
