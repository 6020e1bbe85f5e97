#pragma once
// The simulated world: bodies, gravity, external forces and post-step stages, and the
// explicit step of docs/method.md section 3.
#include <atomic>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/body.hpp"
#include "sim/external_force.hpp"
#include "sim/implicit_viscosity.hpp"
#include "sim/integrator.hpp"
#include "sim/mass_scaling.hpp"
#include "sim/stability_monitor.hpp"
#include "sim/stage_times.hpp"
#include "sim/state_archive.hpp"
#include "sim/time_step.hpp"

namespace fracture::sim {

struct Energies {
  double kinetic = 0;   // J
  double elastic = 0;   // J, from the last force pass
  double gravity = 0;   // J, -sum m g.x (relative to the origin)
  double contact = 0;   // J, penalty potentials and rigid bodies that report one
  double injected = 0;  // J, work done on the world by scripted (kinematic) motion
  double total() const { return kinetic + elastic + gravity + contact; }
};

// The automatic step's bound on a body's highest frequency, node by node:
//   omega_max^2 <= max over the free nodes n of (E_n + sum over the forces f of C_n^f),
// E_n the largest element bound (TetMesh::omegaSqBound, Irons) among the elements around
// n and C_n^f force f's Gershgorin row bound at n (ExternalForce::addNodeOmegaSq). Why:
// split each node's mass m_n into (1 - b_n) m_n for its elements and b_n m_n for the
// forces, b_n = C_n / (E_n + C_n). For positive semi-definite K and K_c,
// lambda_max(K + K_c, M1 + M2) <= max(lambda_max(K, M1), lambda_max(K_c, M2)). An element
// whose corners keep at least (1 - b_n) of their mass, n its corner of largest b_n, has
// lambda_max <= omega_e^2 / (1 - b_n) <= E_n (E_n + C_n) / E_n; the forces' rows over the
// masses b_n m_n sum to C_n / b_n = E_n + C_n. Never above the sum of the terms' largest
// values (the bound before 2026-12-24), equal to it when the stiffest element and the
// largest contact rows meet at one node (docs/method.md section 3).
struct StepBound {
  double step = 0;        // largest stable step before the safety factor, s (0: none)
  double omegaMax = 0;    // 1/s
  double dampingTime = 0; // s
  std::size_t body = 0;   // body that binds the step
  std::size_t node = 0;   // its node that binds it
};

// One term of a body's step bound: the elements' or one external force's share of
// omega_max^2 at the node that binds the body's bound, its largest over the body's free
// nodes, and its explicit damping rate (a bound over all nodes; the rates are summed).
struct StepBoundTerm {
  std::string_view name;   // "elements" or the external force's name (valid while the world lives)
  double omegaSq = 0;      // at the binding node, 1/s^2
  double largest = 0;      // over the free nodes, 1/s^2
  double dampingRate = 0;  // 1/s
};

class World {
public:
  std::vector<Body> bodies;
  std::vector<std::unique_ptr<ExternalForce>> externalForces;
  std::vector<std::unique_ptr<PostStepStage>> postStepStages;
  Vec3 gravity = Vec3(0, 0, -9.81);  // m/s^2
  Integrator integrator = Integrator::SymplecticEuler;
  double safetyFactor = 0;  // 0: kDefaultSafetyFactor
  ContactBound contactBound = ContactBound::Everywhere;  // sim/time_step.hpp
  double requestedStep = 0; // s; 0: automatic
  // Selective mass scaling of elements whose own step falls below the target after a
  // remesh (sim/mass_scaling.hpp). Applies to the automatic step only.
  MassScalingSettings massScaling;

  double time = 0;          // s
  long long steps = 0;
  // Checked at every step boundary by advanceTo: when set, it throws
  // Error(Interrupted) there, leaving the state of a whole step (SIGINT, SIGTERM).
  const std::atomic<bool>* interrupt = nullptr;
  // Resource budget (0: none): reaching it stops the run with Error(Budget), since
  // fracture can grow a mesh without bound.
  std::size_t maxElements = 0, maxNodes = 0;
  StageTimes times;
  StabilityMonitor monitor;

  // Call once the bodies and forces are in place: sizes buffers, picks the step,
  // records the reference energy for the monitor.
  void initialize();
  // One explicit step of length timeStep(); throws Error(Unstable) when the monitor trips.
  void step() { stepBy(dt_); }
  // One step of length h <= timeStep() (to land exactly on a frame time).
  void stepBy(double h);
  // Steps until `time` reaches t, shortening the last step to land on it exactly.
  void advanceTo(double t);
  double timeStep() const { return dt_; }
  StepBound stableStepBound() const;
  // What a body's bound is made of: the elements first, then each external force
  // (`fracture check` prints it: what sets the step); `node`, if given, gets the node
  // that binds it.
  std::vector<StepBoundTerm> stepBoundTerms(std::size_t body, std::size_t* node = nullptr) const;
  // The bound with each force's rows only at its nodes in reach (ContactBound::InReach;
  // a force that cannot tell counts everywhere): never shorter than stableStepBound(),
  // but for the 1e-12 between symplecticStableStep and the search.
  // `told`, if given, is set false when a force could not tell its nodes in reach, and
  // the search stops there (what it returns then is not a bound).
  StepBound inReachStepBound(bool* told = nullptr);
  // The automatic step: safety factor times the stable bound (0 if none exists).
  double automaticStep() const;
  Energies energies() const;
  ForcePassSummary lastForcePass(std::size_t body) const { return lastPass_[body]; }
  // The imex integrator's last viscous solve of a body (converged, 0 iterations, for
  // the other integrators and for bodies without viscosity).
  ViscousSolve lastViscousSolve(std::size_t body) const {
    return body < lastSolve_.size() ? lastSolve_[body] : ViscousSolve{};
  }
  // Conjugate-gradient iterations of the imex integrator since the start (all bodies).
  long long viscousIterations = 0;
  // Mass scaling's target step, s (0 before the first automatic step, or when off).
  double massScalingTarget() const { return massTarget_; }
  // The largest w^2 an element of `body` may have for its own step to be at least `step`:
  // its mode with the body's viscous damping (none under imex, whose viscosity is
  // implicit), contact left out. Mass scaling scales elements down to it
  // (sim/mass_scaling.hpp); `fracture check` uses it to say what longer steps would cost.
  double elementOmegaSqCap(std::size_t body, double step) const;
  // Mass added by scaling, kg, over all bodies, and as a fraction of their own mass.
  double addedMass() const;
  double addedMassFraction() const;
  // Set once, when a body's mass-scaling budget first runs out (the step then falls).
  std::string massScalingWarning;

  // Checkpoints (sim/world_state.cpp): everything that decides the bits of later steps,
  // at a step boundary: time, step count and length, the monitor's reference, every
  // body's mesh, and each external force's and post-step stage's own state. loadState
  // expects a world built from the same scene (same bodies, forces and stages, in
  // order) and throws Error(Input) when the archive does not fit it. Stage times are
  // not part of it (they are wall-clock measurements, not state).
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

private:
  void computeForces(NodeForces& force);
  void integrateImex(double h);
  void refreshStep();
  // One body's bound rows: [0] the elements' E_n, [1 + f] external force f's C_n.
  using BoundRows = std::vector<std::vector<double>>;
  BoundRows boundRows(std::size_t body) const;
  // The terms at the node where they sum highest; a force f counts only where
  // (*inReach)[f][n] is set, unless (*inReach)[f] is empty (inReach null: everywhere).
  std::vector<StepBoundTerm> termsAt(std::size_t body, const BoundRows& rows,
                                     const std::vector<std::vector<std::uint8_t>>* inReach,
                                     std::size_t* binding) const;
  // closedForm: symplecticStableStep for symplectic Euler and imex (the in-reach bound).
  // ContactBound::InReach after every step: the step from inReachStepBound, unless a
  // force cannot tell its reach.
  void followInReachStep();
  StepBound boundOf(std::size_t body, const std::vector<StepBoundTerm>& terms, std::size_t node,
                    bool closedForm = false) const;
  bool applyMassScaling(AddedMassVelocity velocity);
  void checkBudget() const;

  double dt_ = 0;
  // The InReach bound's rows per body and its reach (a quarter of the mean smallest
  // element altitude, m), kept until the next refreshStep or loadState (the rows follow
  // the material positions and masses, which change only there).
  std::vector<BoundRows> inReachRows_;
  std::vector<double> inReachDistance_;
  double massTarget_ = 0;
  std::vector<double> omegaSqCap_;  // per body, the cap for massTarget_ (-1: not yet found)
  NodeForces force_, jerkForce_, accel_;
  std::vector<ForcePassSummary> lastPass_;
  std::vector<ViscousSolve> lastSolve_;
  std::vector<ViscousSolveScratch> solveScratch_;
  std::vector<Vec3> hf_, dv_;
};

}  // namespace fracture::sim
