#include "app/study/probes/axial_frequency_probe.hpp"

#include <cmath>

#include "app/study/axial_mode.hpp"

namespace fracture::app {

void AxialFrequencyProbe::setInitialConditions(ProbedRun& r) {
  requireShape(r, Shape::Type::Box, "box along x, clamped at its low-x end");
  sim::TetMesh& mesh = r.mesh;
  if (r.probe.discreteMode) {
    const auto u = firstAxialMode(r.world.bodies[r.b], r.ext.minX, r.length, r.probe.amplitude);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += u[n];
  } else {
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      mesh.world[n].x() += r.probe.amplitude * std::sin(M_PI * (mesh.material[n].x() - r.ext.minX) / (2 * r.length));
  }
}

void AxialFrequencyProbe::plan(ProbedRun& r) {
  exactFrequency_ = std::sqrt(r.e / r.rho) / (4 * r.length);
  r.endTime = r.probe.periods / exactFrequency_;
}

void AxialFrequencyProbe::afterStep(ProbedRun& r) {
  tip_.times.push_back(r.world.time);
  tip_.values.push_back(meanDisplacement(r.mesh, r.ext.tip, 0));
}

void AxialFrequencyProbe::addQuantities(const ProbedRun&, ProbeResult& result) const {
  result.quantities.push_back({"axial_frequency", "Hz", crossingFrequency(crossingsOf(tip_, 0)), exactFrequency_});
}

}  // namespace fracture::app
