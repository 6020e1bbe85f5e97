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
# Measured (2026-12-25, with the in-reach step, the default since that day, and the
# dampers' caps at the step being taken; `python3 bench/scene_benchmark.py ... --jobs 2
# --threads 1 --keep out`, each scene with `--no-render` and then rendered, two scenes at
# a time on the 2 cores, load 2 to 3): 965,570 steps (999,135 before), 6.8 min for the run
# alone and 7.2 min rendered; step 1.52e-6 s at the start and 1.55e-6 s at the end (the
# Fig. 13 row's wave speed, 323 m/s against the bowls' 102, makes it 3.2x smaller than
# theirs), no mass added; 12 fragments, 6 over 1% of the bowl (59.6, 28.7, 6.9, 1.3, 1.2,
# 1.2%), 1916 -> 2223 elements; kinetic energy under 1% of its 8.0 J peak from 1.13 s,
# 0.22% at 1.5 s; total energy 8.91 -> 0.32 J, falling at every frame. Frames (the README
# sheet): the struck side breaks off in plates and chips; the rest of the bowl stands on
# its rim, mouth sideways, until 1.33 s, then topples and at 1.5 s still rocks on its back
# (its centre at 0.22 m/s between the last two frames). Not at rest by an animator's eye:
# a copy run to 2.0 s (the same command, load 2 to 4) still had it rocking at 0.15 m/s
# (0.21% of the peak kinetic energy), so the scene keeps 1.5 s. Profile (shares of the
# simulation's stage time): viscous solve 47%, fracture test 21%, ground 12%, fragment
# contact 10%, the step bound 4%.
# Again the same day, after the viscous solve's warm start came to follow nodes that
# chatter at the step's own frequency (docs/integrators.md "Imex"; it changes the bits
# of every imex run; `python3 bench/scene_benchmark.py ... --no-render --keep DIR --jobs
# 2 --threads 1`, load 2): the same 965,570 steps and 12 fragments (the largest six of
# the same volumes to 0.1% of the body), kinetic energy 0.172% of its peak at the end
# (0.218% above), 1.27 conjugate-gradient iterations a step against 1.46, 459 s of wall
# time against 406 s.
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
