#include "sim/tet_mesh.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <unordered_map>

#include "sim/face_key.hpp"
#include "sim/material.hpp"
#include "sim/time_step.hpp"

namespace fracture::sim {

double signedVolume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).dot((c - a).cross(d - a)) / 6.0;
}

ShapeGradients shapeGradients(const std::array<Vec3, 4>& m) {
  // Inverting [[m0 m1 m2 m3]; [1 1 1 1]] directly (eq. 16) is equivalent but worse
  // conditioned than inverting the edge matrix Dm = [m1-m0, m2-m0, m3-m0]: the rows
  // of Dm^-1 are the gradients of N1..N3, and N0 = 1 - N1 - N2 - N3.
  Mat3 dm;
  dm << m[1] - m[0], m[2] - m[0], m[3] - m[0];
  const Mat3 inv = dm.inverse();
  ShapeGradients g;
  g.row(1) = inv.row(0);
  g.row(2) = inv.row(1);
  g.row(3) = inv.row(2);
  g.row(0) = -(g.row(1) + g.row(2) + g.row(3));
  return g;
}

double minimumAltitude(const std::array<Vec3, 4>& m) {
  const double vol6 = std::abs((m[1] - m[0]).dot((m[2] - m[0]).cross(m[3] - m[0])));
  double best = std::numeric_limits<double>::infinity();
  for (const auto& f : kTetFaces) {
    const double area2 = (m[f[1]] - m[f[0]]).cross(m[f[2]] - m[f[0]]).norm();
    if (area2 > 0) best = std::min(best, vol6 / area2);  // h = 3 V / A = (6V) / (2A)
  }
  return best;
}

int32_t TetMesh::addNode(const Vec3& materialPosition) {
  material.push_back(materialPosition);
  world.push_back(materialPosition);
  velocity.push_back(Vec3::Zero());
  mass.push_back(0.0);
  fixed.push_back(0);
  return static_cast<int32_t>(material.size() - 1);
}

void TetMesh::updateElement(std::size_t e, const Material& m) {
  const Tet& t = elements[e];
  const std::array<Vec3, 4> corners = {material[t[0]], material[t[1]], material[t[2]], material[t[3]]};
  volume[e] = std::abs(signedVolume(corners[0], corners[1], corners[2], corners[3]));
  beta[e] = shapeGradients(corners);
  omegaSqBound[e] = elementOmegaSqBound(beta[e], volume[e], m);
  ++version;
}

void TetMesh::initialize(const Material& m) {
  const std::size_t ne = elements.size();
  beta.resize(ne);
  volume.resize(ne);
  omegaSqBound.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) updateElement(e, m);
  recomputeMasses(m.density);
  buildIncidence();
  markBoundaryAsOriginal();
}

void TetMesh::recomputeMasses(double density) {
  mass.assign(material.size(), 0.0);
  // Sequential over elements in index order: the same sum for any thread count.
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int32_t n : elements[e]) mass[n] += density * volume[e] / 4.0;
}

void TetMesh::buildIncidence() {
  ++version;
  const std::size_t nn = material.size();
  incidenceStart.assign(nn + 1, 0);
  for (const Tet& t : elements)
    for (int32_t n : t) ++incidenceStart[n + 1];
  for (std::size_t i = 0; i < nn; ++i) incidenceStart[i + 1] += incidenceStart[i];
  incidence.resize(incidenceStart[nn]);
  std::vector<int32_t> fill(incidenceStart.begin(), incidenceStart.end() - 1);
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int c = 0; c < 4; ++c) incidence[fill[elements[e][c]]++] = static_cast<int32_t>(e * 4 + c);
}

void TetMesh::markBoundaryAsOriginal() {
  std::unordered_map<FaceKey, int, FaceKeyHash> count;
  auto key = [&](std::size_t e, int f) { return faceKey(elements[e], f); };
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int f = 0; f < 4; ++f) ++count[key(e, f)];
  originalFaces.assign(elements.size(), 0);
  for (std::size_t e = 0; e < elements.size(); ++e)
    for (int f = 0; f < 4; ++f)
      if (count[key(e, f)] == 1) originalFaces[e] |= uint8_t(1u << f);
}

double TetMesh::totalVolume() const {
  double v = 0;
  for (double x : volume) v += x;
  return v;
}

double TetMesh::totalMass() const {
  double m = 0;
  for (double x : mass) m += x;
  return m;
}

}  // namespace fracture::sim
