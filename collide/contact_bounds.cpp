#include "collide/contact_bounds.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace fracture::collide {

namespace {
std::array<sim::Vec3, 4> materialCorners(const sim::TetMesh& m, std::size_t e) {
  const sim::Tet& t = m.elements[e];
  return {m.material[t[0]], m.material[t[1]], m.material[t[2]], m.material[t[3]]};
}
}  // namespace

std::array<sim::Vec3, 4> worldCorners(const sim::TetMesh& m, std::size_t e) {
  const sim::Tet& t = m.elements[e];
  return {m.world[t[0]], m.world[t[1]], m.world[t[2]], m.world[t[3]]};
}

double maxSectionPerNodeVolume(const sim::TetMesh& m) {
  double best = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const auto x = materialCorners(m, e);
    double area = 0;
    for (const auto& f : sim::kTetFaces)
      area = std::max(area, 0.5 * (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).norm());
    if (m.volume[e] > 0) best = std::max(best, 1.5 * area / (m.volume[e] / 4));
  }
  return best;
}

double maxSectionPerNodeMass(const sim::TetMesh& m) {
  std::vector<double> section(m.nodeCount(), 0.0);
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const auto x = materialCorners(m, e);
    double area = 0;
    for (const auto& f : sim::kTetFaces)
      area = std::max(area, 0.5 * (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).norm());
    for (int32_t n : m.elements[e]) section[n] += 1.5 * area;
  }
  double best = 0;
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (!m.fixed[n] && m.mass[n] > 0) best = std::max(best, section[n] / m.mass[n]);
  return best;
}

double meanMinimumAltitude(const sim::TetMesh& m) {
  double h = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e) h += sim::minimumAltitude(materialCorners(m, e));
  return h / static_cast<double>(std::max<std::size_t>(1, m.elementCount()));
}

double automaticStiffness(const sim::Body& body) {
  const double h = meanMinimumAltitude(body.mesh);
  return h > 0 ? body.material.pWaveModulus() / h : 0.0;
}

double impedance(const sim::Body& body) {
  return body.material.density * body.material.dilatationalWaveSpeed();
}

}  // namespace fracture::collide
