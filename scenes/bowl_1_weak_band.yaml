# Paper Fig. 11's bowl #1 (scenes/bowl_1.yaml: Table 1's toughness 52.9 N, which bounces
# intact) with a toughness field (issue 17): a band 2 cm wide across the bowl, the plane
# x = 0 through its axis, where the toughness is 0.4 of the rest (a `boxes:` entry of
# materials.clay.toughness_field; docs/toughness.md). Everything else is bowl_1.yaml's.
# What it shows: a toughness field directs where a bowl breaks. bowl_1 bounces intact
# (largest v+/tau 0.498 over the run); the band's nodes have 0.4 of the threshold, so the
# same impact takes them to 1.23 and the bowl splits along the band into two halves.
# Measured 2026-12-23, one run each, back to back in the same window (load 7.6 to 10.3
# on 2 shared cores), crack area from the last frame's PLY (fracture faces, both sides;
# bench/scene_checks.py's crack_area):
#   `nice -n 5 fracture --threads 1 run scenes/bowl_1.yaml --no-render --outputs ply
#   --profile`: 1 fragment, crack area 0 m^2, 1916 -> 1916 elements, 31,785 steps, 117 s;
#   total energy 5.49 -> 4.40 J.
#   `nice -n 5 fracture --threads 1 run scenes/bowl_1_weak_band.yaml --profile` (frames
#   rendered): 4 fragments, 2 pieces over 1% (49.5% and 50.5% of the bowl, and two
#   crumbs of 0.01% and 0.03%), crack area 0.0226 m^2, 1916 -> 2074 elements, 51,575
#   steps (the automatic step fell from 4.7e-6 to 2.9e-6 s after the splits), 284 s
#   (74% the viscous solve); 450 nodes failed, 50 split, 400 declined by the remesher;
#   total energy 5.49 -> 2.29 J, falling at every frame. The split is there by 0.01 s.
# Sheet (README): `fracture contact-sheet OUT --frames 0 1 2 3 5 15 --columns 3 --downscale 2`.
name: bowl_1_weak_band
duration: 0.15
frame_rate: 100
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
    toughness: 52.9
    toughness_field:        # a band across the bowl at 0.4 of the toughness (x = 0 +- 1 cm)
      boxes:
        - {min: [-0.01, -1, -1], max: [0.01, 1, 1], factor: 0.4}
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
