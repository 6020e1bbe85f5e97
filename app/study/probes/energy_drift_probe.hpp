#pragma once
// An undamped free body released from a uniform stretch: the relative drift of its
// total energy between the first and the last steps of the run (exact answer 0).
#include <vector>

#include "app/study/probes/probe_kind.hpp"

namespace fracture::app {

class EnergyDriftProbe : public ProbeKind {
 public:
  void setInitialConditions(ProbedRun& r) override;
  void plan(ProbedRun& r) override;
  void beforeStep(const ProbedRun& r) override;
  void afterStep(ProbedRun& r) override;
  void addQuantities(const ProbedRun& r, ProbeResult& result) const override;

 private:
  long long window_ = 1;  // steps averaged at each end
  bool shadow_ = false;   // read the symplectic Euler shadow energy
  bool recording_ = false;  // this step is in a window
  std::vector<sim::Vec3> before_;  // velocities before the step
  double elasticBefore_ = 0;       // J
  double firstEnergy_ = 0, lastEnergy_ = 0;  // J, window means
};

}  // namespace fracture::app
