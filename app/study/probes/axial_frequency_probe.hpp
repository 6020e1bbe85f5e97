#pragma once
// A clamped-free bar along x started in its first axial mode: the tip's oscillation
// frequency against the quarter wave c / (4 L), c = sqrt(E / rho).
#include "app/study/probes/probe_kind.hpp"
#include "app/study/probes/tip_signal.hpp"

namespace fracture::app {

class AxialFrequencyProbe : public ProbeKind {
 public:
  void setInitialConditions(ProbedRun& r) override;
  void plan(ProbedRun& r) override;
  void afterStep(ProbedRun& r) override;
  void addQuantities(const ProbedRun& r, ProbeResult& result) const override;

 private:
  double exactFrequency_ = 0;  // Hz
  TipSignal tip_;              // the tip's mean x displacement
};

}  // namespace fracture::app
