#pragma once
// Stops a run that has gone unstable, with what, where, when and a step to try:
// a non-finite position, velocity or force; an inverted element (det F <= 0); or
// runaway energy (total mechanical energy grown past its start by more than the
// energy scale of the scene, which a dissipative, passive system never does).
#include <cstddef>

namespace fracture::sim {

class World;
class StateWriter;
class StateReader;

class StabilityMonitor {
public:
  // Total energy may exceed its initial value by this many energy scales before the
  // run is called runaway. The energy scale is the initial kinetic + elastic energy,
  // or the work gravity does over the bodies' extent, whichever is larger: an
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
