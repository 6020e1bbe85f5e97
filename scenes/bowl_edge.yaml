# Paper Fig. 13: a clay bowl falling about 1 m onto its edge. Paper: it fails first along
# the leading edge, then develops vertical cracks, then breaks into several large pieces.
# The bowl is bowl_*.yaml's (same mesh: 665 nodes, 1916 elements), turned 105 degrees
# about x so the mouth faces sideways and a little down: the outer corner of the rim is
# the lowest point and strikes first, the rim plane 75 degrees from the floor. (Below 90
# degrees the spherical wall, not the rim, touches first: at 75 degrees the contact is
# 15 degrees of arc, 2.6 cm, short of the rim.) It starts 3 mm above the floor at
# 4.43 m/s, the speed of a 1 m fall (sqrt(2 g h)). The run lasts 1.5 s at 30 frames per
# second (real time), until the pieces lie still.
#
# Table 1's own Fig. 13 row, unchanged (comparison bowl: lambda 0, mu 5.29e7, phi 0,
# psi 198, rho 1013, tau 106). Snapping is the paper's (5 mm, 0.1 rad: the defaults).
# Not in the paper, each measured (the runs: docs/scenes.md, "bowl_edge"):
# - `rolling_resistance: 0.1` on the floor (collide/rolling_resistance.hpp,
#   docs/contact.md; large for hard materials, whose coefficients are of order 0.001 to
#   0.01): without it the two halves rock on their curved backs to the end. Measured
#   2026-12-24 on a copy without the key (the command below): 15 fragments, 6 over 1%
#   (55.4, 32.0, 3.6, 3.4, 2.3, 1.4%), kinetic energy 0.26% of its peak at 1.5 s (under
#   1% from 0.6 s) but the halves' centres still moving at 0.24 and 0.08 m/s in the
#   last frame (bench/scene_checks.py's PLY fragments, frames 44 and 45);
# - the default restitution 0.3 on the floor and between pieces (collide/restitution.hpp);
# - the viscous stress integrated implicitly (`method: imex`, docs/integrators.md; the
#   default, auto, chooses it too).
# Measured (2026-12-25, after friction's stick cap came to be shared over the patches at
# a node, docs/contact.md "Friction"; it changes every run with friction; `python3
# bench/scene_benchmark.py ... --no-render --keep DIR --jobs 1 --threads 1`, one scene
# at a time beside the glass's run, load 2; the frames drawn afterwards from its PLYs by
# `fracture render`, the README sheet): 965,536 steps (965,570 before), 6.0 min (7.6
# before); 7 fragments, 5 over 1% of the bowl (60.6, 26.6, 8.5, 2.1, 1.3%; 12 and 6
# before), 1916 -> 2156 elements; kinetic energy 0.35% of its 8.0 J peak at 1.5 s (0.17%
# before), but under 1% only at the last frame: the largest piece rocks on its back, the
# kinetic energy peaking at 3.0% at 1.03 s and 1.5% at 1.37 s (0.9% and 1.6% before);
# total energy 8.91 -> 0.33 J, falling at every frame; 0.84 conjugate-gradient
# iterations a step (1.27). Frames: the struck side breaks off in plates and chips; the
# rest of the bowl stands on its rim, then topples and still rocks at 1.5 s. Profile
# (shares of the stage time): viscous solve 47%, fracture test 25%, ground 14%, the step
# bound 5%, fragment contact 4%.
# Earlier runs and settings: docs/scenes.md, "bowl_edge".
name: bowl_edge
duration: 1.5
frame_rate: 30
integrator:
  method: imex              # Table 1's viscosity: docs/integrators.md
  time_step: auto
materials:
  clay:
    lambda: 0               # Table 1, Fig. 13 (comparison bowl)
    mu: 5.29e7
    phi: 0
    psi: 198
    density: 1013
    toughness: 106
bodies:
  - name: bowl
    shape: {type: bowl, radius: 0.1, thickness: 0.015}
    mesh_size: 0.015
    material: clay
    position: [0, 0, 0.1]   # rim corner 3 mm above the floor
    orientation: {axis: [1, 0, 0], angle_deg: 105}
    velocity: [0, 0, -4.43] # a 1 m fall
obstacles:
  - type: plane
    point: [0, 0, 0]
    normal: [0, 0, 1]
    friction: 0.4
    rolling_resistance: 0.1 # not in the paper: stops the halves rolling on their rims
render:
  resolution: [640, 360]
  spp: 4
  camera: {position: [0.5, -0.35, 0.25], look_at: [0, 0.02, 0.07], fov_deg: 40}
  bodies:
    bowl: {color: [0.62, 0.30, 0.16], roughness: 0.5}
