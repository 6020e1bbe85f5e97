#pragma once
// Stops a run that has gone unstable, with what, where, when and a step to try:
// a non-finite position, velocity or force; an inverted element (det F <= 0; under
// St. Venant-Kirchhoff only, and told apart from a collapsing material below); or
// runaway energy (total mechanical energy grown past its start by more than the
// energy scale of the scene, which a dissipative, passive system never does).
#include <cstddef>

namespace fracture::sim {

class World;
struct Body;
class StateWriter;
class StateReader;

// Telling a collapsing material from a too-large step: an element that inverts while
// its det F moves by at most this much in a step was being crushed at a rate
// the step resolves (four or more steps per unit of volume change), so a smaller step
// meets the same inversion at the same time (measured on the scenes/stability/ collapse
// cases: README.md "Stability"); a larger jump is the step's instability.
inline constexpr double kResolvedJacobianChange = 0.25;
// det F of element `element` of body `body` at the current positions: the force pass
// that found it inverted saw the step's start, so the two are one step apart.
double jacobianAfterTheStep(const World& world, std::size_t body, std::size_t element);
bool collapseTheStepResolved(double jacobianBefore, double jacobianNow);

// Elements below this volume are refused before the first step (an input error, not
// an instability): the contact law squares overlap volumes and the stable step divides
// by them, so a body of such elements (a mesh scaled by 1e-100, for one) leaves the
// range of double precision (smallest normal 2.2e-308) instead of simulating. 1e-90 m^3
// is an edge of 1e-30 m, far below any solid; its square, 1e-180, keeps 128 decades.
inline constexpr double kMinElementVolume = 1e-90;
// Throws an input error naming the body, the element and its volume when an element is
// below kMinElementVolume or its shape gradients or stable-step bound are not finite.
void requireRepresentableGeometry(const Body& body);
void requireRepresentableGeometry(const World& world);  // every body

class StabilityMonitor {
public:
  // Total energy may exceed its initial value by this many energy scales before the
  // run is called runaway. The energy scale is the initial kinetic + elastic energy
  // (the kinetic energy of dynamic obstacles included), or the work gravity does over
  // the bodies' extent, whichever is larger: an
  // instability grows geometrically, so it crosses any such bound within a few steps,
  // while honest runs (drift well under 1%) stay far below it.
  double runawayFactor = 1.0;
  // Energy is summed over all nodes, so it is checked every this many steps.
  int energyCheckInterval = 50;

  void arm(const World& world);
  // Throws Error(Unstable) naming the cause.
  void check(const World& world) const;
  double energyScale() const { return energyScale_; }
  double referenceEnergy() const { return referenceEnergy_; }
  // Checkpoints (sim/world_state.cpp): the reference taken by arm() at the start.
  void saveState(StateWriter& out) const;
  void loadState(StateReader& in);

private:
  double referenceEnergy_ = 0;
  double energyScale_ = 0;
};

}  // namespace fracture::sim
