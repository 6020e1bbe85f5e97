# Paper Fig. 1: a slab of glass on two supports, shattered by a heavy weight dropped
# onto it (a 10.1 kg sphere, density 19300, a dynamic rigid body arriving at 8 m/s
# just off the centre): many small pieces near the impact, radial cracks farther out.
# Material: Table 1's glass elasticity and density (lambda = mu = 1.04e8, phi 0,
# rho 2588), but:
# - toughness 200 N instead of Table 1's 10140: with 3 cm elements 10140 N (a 4 kg ball at 5 m/s)
#   and 1500 N (10 kg at 5 m/s) gave no crack or 15 node splits in 10 ms; toughness is a force, so
#   mesh-size dependent; 120 N (with max_splits_per_step 10) and 80 N stopped with an
#   inverted element at 6.7 ms and 1.3 ms at this step;
# - psi 676 instead of 6760: the paper's viscosity makes the damping-limited step
#   3.5e-7 s (fracture check), 3.6x below the elastic one, 1.25e-6 s;
# - the step is automatic (it was fixed at 5e-7 s, when the automatic one fell to 1.7e-7 s
#   within 6 ms at toughness 300). Measured 2026-12-18 with mass scaling on (the default,
#   docs/integrators.md), `nice -n 10 fracture run <this scene> --no-render --frames 4`
#   (the first 5 ms; load 6 to 7): first step 1.93e-6 s, 4.02e-7 s at 5 ms (0.21 of the
#   first, below issue 15's one third; dt at frame ends), 9,145 steps, 93 fragments,
#   1620 -> 2382 elements, added mass 2.2e-5 of the slab's: the elements are held at the
#   9.6e-7 s target, what sets the step below it is the contact bound at light nodes
#   (not covered by mass scaling yet). The old fixed 5e-7 s was above that bound;
#   the whole run was not repeated at the automatic step;
# - snapping scaled to the mesh (snap_distance 8 mm, paper 5 mm; snap_angle 0.3 rad,
#   paper 0.1; min_volume_fraction 0.3).
# Fragment-fragment contact is on (contact.self: auto) under the potential contact law
# (docs/contact.md); with the paper's k V law it stopped for runaway energy at 0.9 ms,
# at this step and at 3.9e-7 s, and the scene had to turn it off (self: never).
# Not the paper's stiffness: with Table 1's moduli (E = 2.6e8 Pa, 270x softer than real
# glass) the slab bends visibly before the weight punches through.
# Measured (2026-12-18, fracture run scenes/glass_slab.yaml --no-render, nice, 2 cores
# at load 13 to 20), with commit f67cf86 (the ground then on k V^2 / 2 per element, not
# today's hydrostatic potential): 1620 -> 2350 elements, 574 -> 1885 nodes, 80,000 steps, ran to the
# end; 83 fragments at 5 ms, 122 from 20 ms on, 15 over 1% of the slab (the largest
# 16.5%, 14.7%, 8.4%), smaller near the impact; total energy 355.4 -> 154.5 J, falling
# at every frame (bench/scene_checks.py: 3 of 3 pass); 20 min wall time under that load.
# With the ground's hydrostatic potential (commit 3d76120 on) the same run stopped at
# 18.1 ms: element 2336 of the slab inverted (det F = -8.9e-4), 121 fragments, energy
# falling every frame until then. Not yet resolved (README, Known limits).
# Before, with fragment contact off: 150 fragments, 6 over 1% (the largest 41%), 39 s
# with --no-render at load 3 to 4 (pieces then passed through each other).
name: glass_slab
duration: 0.04
frame_rate: 800
integrator:
  method: symplectic_euler
  time_step: auto
materials:
  glass:
    lambda: 1.04e8
    mu: 1.04e8
    phi: 0
    psi: 676
    density: 2588
    toughness: 200
fracture:
  snap_distance: 0.008
  snap_angle: 0.3
  min_volume_fraction: 0.3
bodies:
  - name: slab
    shape: {type: box, size: [0.4, 0.4, 0.03]}
    mesh_size: 0.03
    material: glass
    position: [0, 0, 0.115]
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.5
  - type: box
    name: support_left
    size: [0.06, 0.5, 0.1]
    position: [-0.17, 0, 0.05]
    friction: 0.5
  - type: box
    name: support_right
    size: [0.06, 0.5, 0.1]
    position: [0.17, 0, 0.05]
    friction: 0.5
  - type: sphere
    name: weight
    radius: 0.05
    motion: dynamic
    density: 19300
    position: [0.01, 0.02, 0.182]
    velocity: [0, 0, -8]
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.45, -0.6, 0.55], look_at: [0, 0, 0.1], up: [0, 0, 1], fov_deg: 40}
  bodies:
    slab: {color: [0.55, 0.75, 0.8], roughness: 0.2}
