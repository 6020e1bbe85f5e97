# Paper Fig. 11, bowl #2 of four: identical bowls dropped from the same height onto a
# hard floor, differing only in toughness (Table 1: 52.9, 39.6, 33.1, 13.2; this one 39.6).
# The bowl starts just above the floor moving at 3.5 m/s, as if dropped from 0.62 m, and
# the run lasts 1.2 s at 30 frames per second (real time), until the pieces lie still.
#
# Table 1's bowl row, unchanged: lambda 2.65e6, mu 3.97e6, phi 264, psi 397, rho 1013,
# tau 39.6 (a force, as the paper's; the strength it means at this mesh_size 0.015 is
# in docs/toughness.md). Snapping is the paper's (5 mm, 0.1 rad: the defaults).
# Not in the paper, each measured (the runs: docs/scenes.md, "bowl_2"):
# - the viscous stress is integrated implicitly (`method: imex`, docs/integrators.md):
#   Table 1's phi and psi then leave the step bound, which with symplectic Euler they
#   hold at 1.27e-7 s, 37x below this step;
# - the floor and the pieces have the default restitution 0.3 (`restitution`,
#   `contact.restitution`; collide/restitution.hpp, README "Restitution"): a damper on a
#   piece's rigid rebound, without which bowl_3's halves bounced until 1.9 s.
# The four bowls end in 1, 1, 1 and 22 fragments (2026-12-25): not strictly rising as in the paper
# (bowl #1, #2 and #3 stay whole here; bowl #3 broke in two under the step bound before
# the node-by-node one, and did under some steps 0.5% apart: docs/scenes.md, "bowl_3").
# Measured (2026-12-25, with the in-reach step, the default since that day, and the
# dampers' caps at the step being taken; `python3 bench/scene_benchmark.py ... --jobs 2
# --threads 1 --keep out`, each scene with `--no-render` and then rendered, two scenes at
# a time on the 2 cores, load 2 to 3): 245,270 steps (257,217 before), 99 s for the run alone and
# 102 s rendered; the step 4.79e-6 s at the start and 4.91e-6 s at the end, no mass
# added. A crack runs into the wall at the first impact but the bowl holds together (1
# fragment, 1916 -> 2027 elements), then rocks and lies still: kinetic energy under 1% of
# its 5.0 J peak from 1.1 s, 0.10% at 1.2 s; total energy 5.49 -> 0.57 J, falling at every
# frame. Unlike the paper's bowl #2 it does not come apart (0.15 s runs with wider
# snapping broke it in two: docs/scenes.md). Profile (shares of the simulation's stage
# time): viscous solve 57%, fracture test 20%, ground 7%, the step bound 4%.
# Again the same day, after the viscous solve's warm start came to follow nodes that
# chatter at the step's own frequency (docs/integrators.md "Imex"; it changes the bits
# of every imex run; `python3 bench/scene_benchmark.py ... --no-render --keep DIR --jobs
# 2 --threads 1`, load 2): the same 245,270 steps and 1 fragment (whole), kinetic energy
# 0.096% of its peak at the end (0.096% above), 1.97 conjugate-gradient iterations a
# step against 3.11, 92 s of wall time against 99 s.
# Earlier runs and settings: docs/scenes.md, "bowl_2".
name: bowl_2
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
    toughness: 39.6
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
