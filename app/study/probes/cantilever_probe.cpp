#include "app/study/probes/cantilever_probe.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::app {

namespace {

// w(t) = w_s (1 - cos w t) + higher modes: the mean over whole periods is the static
// deflection. Whole periods: between the first crossing of the mean and the last one an
// even number of crossings later (a half period between two crossings is all one sign
// of the cosine), refined once.
double staticDeflection(const TipSignal& s) {
  const std::vector<double>&times = s.times, &values = s.values;
  double mean = 0;
  for (double v : values) mean += v / std::max<std::size_t>(values.size(), 1);
  for (int pass = 0; pass < 2; ++pass) {
    auto c = crossingsOf(s, mean);
    if (c.size() % 2 == 0 && !c.empty()) c.pop_back();
    if (c.size() < 3) break;
    double sum = 0, span = 0;
    for (std::size_t i = 1; i < times.size(); ++i)
      if (times[i] > c.front() && times[i] <= c.back()) sum += values[i] * (times[i] - times[i - 1]), span += times[i] - times[i - 1];
    if (span > 0) mean = sum / span;
  }
  return mean;
}

}  // namespace

void CantileverProbe::plan(ProbedRun& r) {
  const Shape& s = requireShape(r, Shape::Type::Box, "box along x, clamped at its low-x end");
  const double h = s.size.z(), g = r.scene.gravity.norm(), e = r.e, rho = r.rho, length = r.length;
  // Euler-Bernoulli: w = q L^4 / (8 E I) with q = rho g b h, I = b h^3 / 12;
  // f1 = (1.8751^2 / 2 pi L^2) sqrt(E I / rho A).
  exactDeflection_ = 1.5 * rho * g * std::pow(length, 4) / (e * h * h);
  exactFrequency_ = 1.875104 * 1.875104 / (2 * M_PI * length * length) * std::sqrt(e * h * h / (12 * rho));
  r.endTime = r.probe.periods / exactFrequency_;
}

void CantileverProbe::afterStep(ProbedRun& r) {
  tip_.times.push_back(r.world.time);
  tip_.values.push_back(-meanDisplacement(r.mesh, r.ext.tip, 2));
}

void CantileverProbe::addQuantities(const ProbedRun&, ProbeResult& result) const {
  const double mean = staticDeflection(tip_);
  result.quantities.push_back({"tip_deflection", "m", mean, exactDeflection_});
  result.quantities.push_back({"bending_frequency", "Hz", crossingFrequency(crossingsOf(tip_, mean)), exactFrequency_});
}

}  // namespace fracture::app
