#include "sim/tet_mesh.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <unordered_map>

#include "sim/check.hpp"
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

double meanMinimumAltitude(const TetMesh& m) {
  double h = 0;
  for (const Tet& t : m.elements) h += minimumAltitude({m.material[t[0]], m.material[t[1]], m.material[t[2]], m.material[t[3]]});
  return h / static_cast<double>(std::max<std::size_t>(1, m.elementCount()));
}

int32_t TetMesh::addNode(const Vec3& materialPosition) {
  // A copy first: the argument may be an element of `material` (the collide tests cut a
  // mesh with addNode(m.material[n])), which the first push_back can reallocate; reading it again
  // for `world` was a use after free (AddressSanitizer, test_contact_patch).
  const Vec3 u = materialPosition;
  material.push_back(u);
  world.push_back(u);
  velocity.push_back(Vec3::Zero());
  mass.push_back(0.0);
  fixed.push_back(0);
  return static_cast<int32_t>(material.size() - 1);
}

void TetMesh::updateElement(std::size_t e, const Materials& mats) {
  const Material& m = mats[elementMaterial(e)];
  const Tet& t = elements[e];
  for (int32_t n : t) FRACTURE_CHECK(n >= 0 && std::size_t(n) < material.size(), "element " + std::to_string(e));
  const std::array<Vec3, 4> corners = {material[t[0]], material[t[1]], material[t[2]], material[t[3]]};
  volume[e] = std::abs(signedVolume(corners[0], corners[1], corners[2], corners[3]));
  beta[e] = shapeGradients(corners);
  omegaSqBound[e] = elementOmegaSqBound(beta[e], volume[e], m) / elementMassScale(e);
  noteElementChanged(e);
}

void TetMesh::updateElementCheaply(std::size_t e, const Materials& mats) {
  const Material& m = mats[elementMaterial(e)];
  const Tet& t = elements[e];
  for (int32_t n : t) FRACTURE_CHECK(n >= 0 && std::size_t(n) < material.size(), "element " + std::to_string(e));
  const std::array<Vec3, 4> corners = {material[t[0]], material[t[1]], material[t[2]], material[t[3]]};
  volume[e] = std::abs(signedVolume(corners[0], corners[1], corners[2], corners[3]));
  beta[e] = shapeGradients(corners);
  omegaSqBound[e] = elementOmegaSqCheapBound(beta[e], volume[e], m) / elementMassScale(e);
  noteElementChanged(e);
}

int TetMesh::settleOmegaSqBounds(const Materials& m) {
  int computed = 0;
  while (!omegaSqBound.empty()) {
    const std::size_t e = static_cast<std::size_t>(
        std::max_element(omegaSqBound.begin(), omegaSqBound.end()) - omegaSqBound.begin());
    const double exact = elementOmegaSqBound(beta[e], volume[e], m[elementMaterial(e)]) / elementMassScale(e);
    ++computed;
    // Equal bits: it was exact already (the same arithmetic on the same data). A NaN
    // bound (a degenerate element) ends it too: the monitor reports those.
    if (exact == omegaSqBound[e] || !(exact == exact)) {
      omegaSqBound[e] = exact;
      break;
    }
    omegaSqBound[e] = exact;
  }
  return computed;
}

void TetMesh::noteElementChanged(std::size_t e) {
  const bool continuous = changeLogEnd == version;
  ++version;
  if (!continuous || changeLog.size() > elements.size() + 64) {  // caches behind it rebuild once
    changeLog.clear();
    changeLogStart = version - 1;
  }
  changeLog.emplace_back(version, static_cast<int32_t>(e));
  changeLogEnd = version;
}

void TetMesh::initialize(const Materials& m) {
  const std::size_t ne = elements.size();
  if (materialIndex.size() != ne) materialIndex.clear();  // elements edited by hand: material 0
  beta.resize(ne);
  volume.resize(ne);
  omegaSqBound.resize(ne);
  if (massScale.size() != ne) massScale.clear();  // elements edited by hand: unscaled
  for (std::size_t e = 0; e < ne; ++e) updateElement(e, m);
  recomputeMasses(m);
  buildIncidence();
  markBoundaryAsOriginal();
  FRACTURE_CHECK(world.size() == material.size() && velocity.size() == material.size() &&
                     mass.size() == material.size() && fixed.size() == material.size(),
                 "per-node arrays of different lengths");
}

void TetMesh::recomputeMasses(const Materials& m) {
  mass.assign(material.size(), 0.0);
  // Sequential over elements in index order: the same sum for any thread count.
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const double density = m[elementMaterial(e)].density;
    for (int32_t n : elements[e]) mass[n] += density * volume[e] * elementMassScale(e) / 4.0;
  }
}

double TetMesh::lumpedMass(int32_t node, const Materials& m) const {
  double sum = 0.0;
  for (int32_t k = incidenceStart[node]; k < incidenceStart[node + 1]; ++k) {
    const std::size_t e = static_cast<std::size_t>(incidence[k] / 4);
    sum += m[elementMaterial(e)].density * volume[e] * elementMassScale(e) / 4.0;
  }
  return sum;
}

double TetMesh::addedMass(const Materials& m) const {
  double sum = 0.0;
  for (std::size_t e = 0; e < massScale.size(); ++e)
    sum += (massScale[e] - 1.0) * m[elementMaterial(e)].density * volume[e];
  return sum;
}

void TetMesh::buildIncidence() {
  // Callers may have edited elements directly: caches must rebuild, not update.
  ++version;
  changeLog.clear();
  changeLogStart = changeLogEnd = version;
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

void TetMesh::updateIncidence(const std::vector<int32_t>& changed, const std::vector<int32_t>& oldNodes) {
  // Elements are what the log tracks; the incidence itself changes no cached element data.
  if (changeLogEnd == version) ++changeLogEnd;
  ++version;
  const std::size_t nn = material.size();
  const std::size_t oldNodeCount = incidenceStart.empty() ? 0 : incidenceStart.size() - 1;
  // Nodes whose lists change: those the changed elements had or have, and new nodes.
  std::vector<int32_t> nodes(oldNodes);
  for (int32_t e : changed)
    for (int32_t v : elements[e]) nodes.push_back(v);
  for (std::size_t v = oldNodeCount; v < nn; ++v) nodes.push_back(static_cast<int32_t>(v));
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());

  // Their new lists: the old entries of unchanged elements, merged with the changed
  // elements' corners (both sorted by element, so the merge keeps incidence order).
  std::vector<int32_t> lists, listStart{0};
  lists.reserve(nodes.size() * 24);
  auto isChanged = [&](int32_t e) { return std::binary_search(changed.begin(), changed.end(), e); };
  std::vector<int32_t> fresh;
  for (int32_t v : nodes) {
    fresh.clear();
    for (int32_t e : changed)
      for (int c = 0; c < 4; ++c)
        if (elements[e][c] == v) fresh.push_back(e * 4 + c);
    std::size_t f = 0;
    if (static_cast<std::size_t>(v) < oldNodeCount)
      for (int32_t k = incidenceStart[v]; k < incidenceStart[v + 1]; ++k) {
        const int32_t entry = incidence[k];
        if (isChanged(entry / 4)) continue;
        while (f < fresh.size() && fresh[f] < entry) lists.push_back(fresh[f++]);
        lists.push_back(entry);
      }
    while (f < fresh.size()) lists.push_back(fresh[f++]);
    listStart.push_back(static_cast<int32_t>(lists.size()));
  }

  // Lay out the new arrays: unchanged nodes' runs copied whole between the changed ones.
  std::vector<int32_t> start(nn + 1);
  std::vector<int32_t> out;
  out.reserve(incidence.size() + lists.size());
  std::size_t next = 0;  // index into nodes
  for (std::size_t v = 0; v < nn;) {
    if (next < nodes.size() && static_cast<std::size_t>(nodes[next]) == v) {
      start[v] = static_cast<int32_t>(out.size());
      out.insert(out.end(), lists.begin() + listStart[next], lists.begin() + listStart[next + 1]);
      ++next;
      ++v;
      continue;
    }
    // A run of unchanged old nodes [v, end): their entries are contiguous in the old array.
    const std::size_t end = next < nodes.size() ? static_cast<std::size_t>(nodes[next]) : nn;
    const int32_t shift = static_cast<int32_t>(out.size()) - incidenceStart[v];
    for (std::size_t u = v; u < end; ++u) start[u] = incidenceStart[u] + shift;
    out.insert(out.end(), incidence.begin() + incidenceStart[v], incidence.begin() + incidenceStart[end]);
    v = end;
  }
  start[nn] = static_cast<int32_t>(out.size());
  incidenceStart.swap(start);
  incidence.swap(out);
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
