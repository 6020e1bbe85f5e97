# Variant of bowl_3.yaml with a toughness that does not depend on the mesh: the same
# bowl, Table 1's bowl #3 tau 33.1 N given as the tensile strength it means at this
# scene's mesh_size 0.015 (tau / median node cross-section 1.074e-4 m^2 = 3.081e5 Pa,
# docs/toughness.md). At mesh_size 0.015 each node's threshold is sigma_c A_n (median
# 33.1 N, 10.2 to 53.9 N by node); on a finer mesh the thresholds shrink with the nodes'
# cross-sections, so the clay stays as strong, where bowl_3.yaml's fixed 33.1 N gets
# tougher. Everything else, departures from the paper included, is bowl_3.yaml's (its
# header): Table 1's viscosity with imex, the paper's snapping, restitution 0.3, 1.2 s
# at 30 fps.
# Measured (2026-12-24, the mesh-convergence check run to rest: `nice -n 10 python3
# bench/scene_checks.py --convergence scenes/bowl_3.yaml`, which runs bowl_3.yaml with
# this strength and with its 33.1 N at mesh_size x 1, 1/1.4 and 1/2, 2 threads each,
# beside other runs, load 2 to 7; 1260 s of CPU for the six runs):
#   mesh_size 0.015 (1916 elements), this scene: 412,434 steps, 4 fragments, 2 over 1%
#   (58.0, 42.0%), crack area 0.0228 m^2 (both faces), 1916 -> 2052 elements; kinetic
#   energy 2.0% of its peak at 1.2 s, the halves still rocking (not at rest by the 1%
#   test); bowl_3.yaml's 33.1 N: 2 fragments (67.9, 32.1%), 0.0205 m^2.
#   mesh_size 0.0107 (3749 elements): 6 fragments, 2 over 1% (53.7, 46.2%), 0.0268 m^2
#   (2.1% of the peak kinetic energy left); with 33.1 N: whole, no crack.
#   mesh_size 0.0075 (11,407 elements): whole (a crack of 0.0118 m^2 that does not run
#   through); with 33.1 N: whole, no crack.
# So the strength holds the outcome between the two coarser meshes, but the finest does
# not break in two: the check "pieces over 1% and crack area within 25% between the two
# finest" fails (2 against 1 pieces, 0.0268 against 0.0118 m^2), where the raw tau fails
# it by not breaking at either. The earlier 0.08 s runs (viscosity / 100, symplectic
# Euler, wider snapping) are in docs/toughness.md.
name: bowl_3_strength
duration: 1.2
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity: docs/integrators.md
  time_step: auto
materials:
  clay:
    lambda: 2.65e6
    mu: 3.97e6
    phi: 264               # Table 1
    psi: 397               # Table 1
    density: 1013
    strength: 3.081e5      # Pa; Table 1's 33.1 N at mesh_size 0.015 (docs/toughness.md)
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
