#pragma once
// A clamped-free beam along x sagging under gravity -z: the tip's mean deflection
// against Euler-Bernoulli's q L^4 / (8 E I), and its first bending frequency.
#include "app/study/probes/probe_kind.hpp"
#include "app/study/probes/tip_signal.hpp"

namespace fracture::app {

class CantileverProbe : public ProbeKind {
 public:
  void plan(ProbedRun& r) override;
  void afterStep(ProbedRun& r) override;
  void addQuantities(const ProbedRun& r, ProbeResult& result) const override;

 private:
  double exactDeflection_ = 0, exactFrequency_ = 0;  // m, Hz
  TipSignal tip_;                                     // the tip's mean deflection (-z displacement)
};

}  // namespace fracture::app
