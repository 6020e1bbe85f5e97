#pragma once
// Selective mass scaling, as explicit codes do it (LS-DYNA's and Abaqus's "mass
// scaling"): an element whose own stable step falls below a target step gets mass, so
// that its modal bound w^2 = lambda_max(K_e) / (s rho vol / 4) comes down to the bound
// the target step allows (docs/integrators.md, "Mass scaling"). Remeshing leaves
// slivers whose own step is far below the mesh's; scaling their few grams keeps the
// step of the whole body from following them down.
//
// The added mass is an element's (its factor s >= 1 in TetMesh::massScale), lumped to
// its corners like eq. 25, so the element eigenvalue inequality behind the automatic
// step (sim/time_step.hpp) holds with the scaled masses as it did without. A node
// that gains mass dm keeps its momentum, m v = (m + dm) v': its kinetic energy falls by
// the factor m / (m + dm), it never rises. Mass is never taken away.
#include "sim/integrator.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

class Materials;

struct MassScalingSettings {
  bool enabled = true;
  // Target step h_target = targetFraction x the first automatic step. The first step is
  // set by the stiffest element of the meshed (unremeshed) body, so with a fraction up to
  // 1 no element is scaled at the start and a run whose step never halves is the paper's
  // bit for bit; one half (the default) leaves room under issue 15's target (the step
  // never below 1/3 of its first) for the contact terms that the element bounds do not
  // include. Above 1, the mesh's stiffest elements (a gmsh bowl's few flat ones) get mass
  // at the start so the step can be that many times the first; the contact terms and the
  // budget may hold it lower (docs/integrators.md, "Mass scaling").
  double targetFraction = 0.5;
  // Budget per body: at most this fraction of the body's own (unscaled) mass is added.
  // Once spent, the step is allowed to fall (World reports it once).
  double maxAddedMassFraction = 0.01;
};

// The largest element w^2 whose own step (safety x the integrator's stable step on a
// mode of w^2 with the body's stiffness-proportional damping time, systemStableStep)
// is at least hTarget; 0 when no w reaches it (forward Euler's damping-limited step).
double omegaSqForStep(Integrator integrator, double dampingTime, double safety, double hTarget);

struct MassScalingResult {
  double addedMass = 0;      // kg added by this call
  int elementsScaled = 0;
  bool budgetExhausted = false;  // some element stays above omegaSqCap
};

// How a node that gains mass moves on: during a run it keeps its momentum, m v =
// (m + dm) v' (its kinetic energy falls by m / (m + dm), it never rises); at the start
// the added mass is part of the initial condition and moves at the scene's velocity.
enum class AddedMassVelocity { KeepMomentum, Initial };

// Scales every element of `mesh` whose own bound is above omegaSqCap (1/s^2) so that it
// equals the cap, adding at most `budget` kg; when the elements need more, they are
// scaled to the lowest common cap that fits the budget. Recomputes the masses of the
// corners it touched and, with KeepMomentum, scales their velocities so momentum is
// conserved. Sequential, in element order: the same bits for any thread count.
MassScalingResult scaleMasses(TetMesh& mesh, const Materials& m, double omegaSqCap, double budget,
                              AddedMassVelocity velocity = AddedMassVelocity::KeepMomentum);

}  // namespace fracture::sim
