#pragma once
// A mesh's elastic energy (the sum of sim::elementEnergy) and its internal forces (one
// sim::addInternalForces pass): the pair a gradient check compares, f = -dW/dx.
#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/internal_force.hpp"

namespace fracture::test {

inline double elasticEnergy(const sim::TetMesh& m, const sim::Material& mat) {
  double e = 0;
  for (std::size_t i = 0; i < m.elementCount(); ++i)
    e += sim::elementEnergy(sim::deformationGradient(m, i), m.volume[i], mat);
  return e;
}

inline std::vector<sim::Vec3> internalForces(const sim::TetMesh& m, const sim::Material& mat) {
  sim::ForceScratch s;
  std::vector<sim::Vec3> f(m.nodeCount(), sim::Vec3::Zero());
  sim::addInternalForces(m, mat, s, f);
  return f;
}

// max |f + dW/dx| over the node coordinates, dW/dx by central differences of step h
// (m), relative to the largest node force. The caller picks h: the error is
// O(h^2 f''') + O(eps W / h).
inline double forceGradientError(sim::TetMesh& m, const sim::Material& mat, double h) {
  const std::vector<sim::Vec3> f = internalForces(m, mat);
  double worst = 0, scale = 0;
  for (const sim::Vec3& v : f) scale = std::max(scale, v.norm());
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    for (int a = 0; a < 3; ++a) {
      const double x0 = m.world[n][a];
      m.world[n][a] = x0 + h;
      const double ep = elasticEnergy(m, mat);
      m.world[n][a] = x0 - h;
      const double em = elasticEnergy(m, mat);
      m.world[n][a] = x0;
      worst = std::max(worst, std::abs(-(ep - em) / (2 * h) - f[n][a]));
    }
  return worst / scale;
}

}  // namespace fracture::test
