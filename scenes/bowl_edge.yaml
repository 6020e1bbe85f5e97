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
# Measured (2026-12-24, after the node-by-node step bound, `nice -n 5 fracture --threads 1
# run scenes/bowl_edge.yaml --profile --checkpoint-every 6`, rendered, beside one to three
# other processes, load 2 to 4: 7.6 min of wall time, 412 s of CPU): 999,135 steps
# (1,045,172 under the bound before), step 1.50e-6 s throughout (the Fig. 13 row's wave
# speed, 323 m/s against the bowls' 102, makes it 3.2x smaller than theirs), no mass
# added; 8 fragments, 4 over 1% of the bowl (55.8, 29.6, 7.4, 6.5%), 1916 -> 2281
# elements; kinetic energy under 1% of its 8.0 J peak from 0.3 s and under 0.0001% at
# 1.5 s (every piece still); total energy 8.91 -> 0.79 J, falling at every frame. Frames
# (the README sheet): the struck side breaks off in plates and a chip; the rest of the
# bowl stands on its rim, mouth sideways, with the plates in front of it, still from about
# 0.6 s. Profile: viscous solve 38%, fragment contact 27% (two of the pieces rest against
# each other; 1% in the run before), fracture test 19%, ground 10%, forces 3%, rendering 2%.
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
