#include "collide/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

namespace fracture::collide {

namespace {

bool contains(const sim::Tet& t, int32_t n) { return t[0] == n || t[1] == n || t[2] == n || t[3] == n; }

// Bit f set if local face f of element e belongs to no other element: the other elements
// around the face's first node (the mesh's incidence) are searched for its other two.
uint8_t boundaryFaceBits(const sim::TetMesh& m, int32_t e) {
  const sim::Tet& t = m.elements[e];
  uint8_t bits = 0;
  for (int f = 0; f < 4; ++f) {
    const int32_t a = t[sim::kTetFaces[f][0]], b = t[sim::kTetFaces[f][1]], c = t[sim::kTetFaces[f][2]];
    bool shared = false;
    for (int32_t k = m.incidenceStart[a]; k < m.incidenceStart[a + 1] && !shared; ++k) {
      const int32_t g = m.incidence[k] / 4;  // e * 4 + corner
      shared = g != e && contains(m.elements[g], b) && contains(m.elements[g], c);
    }
    if (!shared) bits |= uint8_t(1u << f);
  }
  return bits;
}

// Everything else from faceMask, in element order: O(E + N).
void assemble(const sim::TetMesh& m, MeshBoundary& out) {
  std::vector<double> area(m.nodeCount(), 0.0);
  std::vector<uint8_t> boundaryNode(m.nodeCount(), 0);
  out.faces.clear();
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    if (!out.faceMask[e]) continue;
    const sim::Tet& t = m.elements[e];
    for (int f = 0; f < 4; ++f) {
      if (!(out.faceMask[e] & (1u << f))) continue;
      const auto& local = sim::kTetFaces[f];
      const std::array<int32_t, 3> k{t[local[0]], t[local[1]], t[local[2]]};
      out.faces.push_back(k);
      const double a = 0.5 * (m.material[k[1]] - m.material[k[0]]).cross(m.material[k[2]] - m.material[k[0]]).norm();
      for (int32_t n : k) {
        area[n] += a / 3.0;
        boundaryNode[n] = 1;
      }
    }
  }
  out.elements.clear();
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const sim::Tet& t = m.elements[e];
    if (boundaryNode[t[0]] || boundaryNode[t[1]] || boundaryNode[t[2]] || boundaryNode[t[3]])
      out.elements.push_back(int32_t(e));
  }
  out.nodes.clear();
  out.nodeArea.clear();
  out.nodeIndex.assign(m.nodeCount(), -1);
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (boundaryNode[n]) {
      out.nodeIndex[n] = int32_t(out.nodes.size());
      out.nodes.push_back(int32_t(n));
      out.nodeArea.push_back(area[n]);
    }
}

}  // namespace

MeshBoundary meshBoundary(const sim::TetMesh& m) {
  MeshBoundary out;
  out.faceMask.resize(m.elementCount());
  for (std::size_t e = 0; e < m.elementCount(); ++e) out.faceMask[e] = boundaryFaceBits(m, int32_t(e));
  assemble(m, out);
  return out;
}

void updateMeshBoundary(const sim::TetMesh& m, MeshBoundary& boundary, std::span<const int32_t> recheck) {
  boundary.faceMask.resize(m.elementCount(), 0);
  for (int32_t e : recheck) boundary.faceMask[e] = boundaryFaceBits(m, e);
  assemble(m, boundary);
}

void nodeAreaNormals(const sim::TetMesh& m, const MeshBoundary& boundary, std::vector<sim::Vec3>& out) {
  out.assign(boundary.nodes.size(), sim::Vec3::Zero());
  for (const auto& f : boundary.faces) {
    const sim::Vec3 n = (m.world[f[1]] - m.world[f[0]]).cross(m.world[f[2]] - m.world[f[0]]) / 6.0;  // area / 3
    for (int32_t v : f) out[boundary.nodeIndex[v]] += n;
  }
}

}  // namespace fracture::collide
