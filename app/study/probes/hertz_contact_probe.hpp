#pragma once
// An elastic sphere hitting the ground plane: the first contact's peak force and
// duration against Hertz's for a rigid plane.
#include "app/study/probes/probe_kind.hpp"
#include "sim/external_force.hpp"

namespace fracture::app {

class HertzContactProbe : public ProbeKind {
 public:
  void plan(ProbedRun& r) override;
  void afterStep(ProbedRun& r) override;
  void addQuantities(const ProbedRun& r, ProbeResult& result) const override;

 private:
  sim::NodeForces contactForce_;  // the ground's force at the new state
  double peakForce_ = 0, contactStart_ = -1, contactEnd_ = -1;  // N, s, s (-1: not yet)
  bool contactOver_ = false;
};

}  // namespace fracture::app
