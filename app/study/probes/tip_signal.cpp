#include "app/study/probes/tip_signal.hpp"

#include <limits>

namespace fracture::app {

double meanDisplacement(const sim::TetMesh& m, const std::vector<std::size_t>& nodes, int axis) {
  double s = 0;
  for (std::size_t n : nodes) s += m.world[n][axis] - m.material[n][axis];
  return s / nodes.size();
}

std::vector<double> crossingsOf(const TipSignal& s, double offset) {
  const std::vector<double>&t = s.times, &v = s.values;
  std::vector<double> c;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double a = v[i - 1] - offset, b = v[i] - offset;
    if ((a > 0) != (b > 0)) c.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
  }
  return c;
}

double crossingFrequency(const std::vector<double>& crossings) {
  if (crossings.size() < 3) return std::numeric_limits<double>::quiet_NaN();
  return (crossings.size() - 1) / (2 * (crossings.back() - crossings.front()));
}

}  // namespace fracture::app
