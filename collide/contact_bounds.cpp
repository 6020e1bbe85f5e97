#include "collide/contact_bounds.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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
  const std::vector<double> s = sectionPerNodeMass(m);
  return s.empty() ? 0.0 : *std::max_element(s.begin(), s.end());
}

std::vector<double> sectionPerNodeMass(const sim::TetMesh& m) {
  // Every remesh asks for this again (each contact force, for its stiffness and its
  // damping bound), so it runs in parallel: element sections first, then each node's
  // sum in incidence order, which is element order, the order of the sequential sum.
  const std::size_t ne = m.elementCount(), nn = m.nodeCount();
  std::vector<double> area(ne);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ne, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const auto x = materialCorners(m, e);
      double a = 0;
      for (const auto& f : sim::kTetFaces) a = std::max(a, 0.5 * (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).norm());
      area[e] = 1.5 * a;
    }
  });
  std::vector<double> section(nn, 0.0);
  const bool incidence = m.incidenceStart.size() == nn + 1 && m.incidence.size() == 4 * ne;
  if (incidence) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nn, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t n = r.begin(); n < r.end(); ++n) {
        double sum = 0.0;
        for (int32_t k = m.incidenceStart[n]; k < m.incidenceStart[n + 1]; ++k) sum += area[m.incidence[k] / 4];
        section[n] = sum;
      }
    });
  } else {  // a mesh without incidence (never initialized): the plain sum
    for (std::size_t e = 0; e < ne; ++e)
      for (int32_t n : m.elements[e]) section[n] += area[e];
  }
  for (std::size_t n = 0; n < nn; ++n) section[n] = !m.fixed[n] && m.mass[n] > 0 ? section[n] / m.mass[n] : 0.0;
  return section;
}

double automaticStiffness(const sim::Body& body) {
  const double h = sim::meanMinimumAltitude(body.mesh);
  return h > 0 ? body.materials().maxPWaveModulus() / h : 0.0;  // the stiffest material
}

namespace {
// Largest face area and surface area of element e, material frame.
std::pair<double, double> faceAreas(const sim::TetMesh& m, std::size_t e) {
  const auto x = materialCorners(m, e);
  double largest = 0, sum = 0;
  for (const auto& f : sim::kTetFaces) {
    const double a = 0.5 * (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).norm();
    largest = std::max(largest, a);
    sum += a;
  }
  return {largest, sum};
}
}  // namespace

double meanFaceArea(const sim::TetMesh& m) {
  double sum = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e) sum += faceAreas(m, e).second / 4;
  return sum / static_cast<double>(std::max<std::size_t>(1, m.elementCount()));
}

double automaticPotentialStiffness(const sim::Body& body) {
  const double a = meanFaceArea(body.mesh);
  return a > 0 ? automaticStiffness(body) / a : 0.0;
}

std::vector<double> potentialRowPerNodeMass(const sim::TetMesh& m) {
  const std::size_t ne = m.elementCount(), nn = m.nodeCount();
  std::vector<double> product(ne);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ne, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t e = r.begin(); e < r.end(); ++e) {
      const auto [largest, sum] = faceAreas(m, e);
      product[e] = largest * sum;
    }
  });
  std::vector<double> row(nn, 0.0);
  for (std::size_t e = 0; e < ne; ++e)
    for (int32_t n : m.elements[e]) row[n] += product[e];
  for (std::size_t n = 0; n < nn; ++n) row[n] = !m.fixed[n] && m.mass[n] > 0 ? row[n] / m.mass[n] : 0.0;
  return row;
}

double maxElementSurface(const sim::TetMesh& m) {
  double best = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e) best = std::max(best, faceAreas(m, e).second);
  return best;
}

double impedance(const sim::Body& body) {
  return body.materials().maxImpedance();
}

}  // namespace fracture::collide
