#include "collide/mesh_proximity.hpp"

#include <algorithm>

namespace fracture::collide {

namespace {

void findNeighbours(const sim::TetMesh& mesh, int32_t n, std::vector<int32_t>& out) {
  out.clear();
  for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k)
    for (int32_t v : mesh.elements[mesh.incidence[k] / 4])  // e * 4 + corner
      if (v != n) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

}  // namespace

NodeNeighbours nodeNeighbours(const sim::TetMesh& mesh) {
  NodeNeighbours out;
  out.of.resize(mesh.nodeCount());
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) findNeighbours(mesh, int32_t(n), out.of[n]);
  return out;
}

void updateNodeNeighbours(const sim::TetMesh& mesh, NodeNeighbours& neighbours, std::span<const int32_t> touched) {
  const std::size_t known = neighbours.of.size();
  neighbours.of.resize(mesh.nodeCount());
  for (int32_t n : touched) findNeighbours(mesh, n, neighbours.of[n]);
  for (std::size_t n = known; n < mesh.nodeCount(); ++n) findNeighbours(mesh, int32_t(n), neighbours.of[n]);
}

bool nearInMesh(const NodeNeighbours& neighbours, const sim::TetMesh& mesh, int32_t e, int32_t f) {
  const sim::Tet& a = mesh.elements[e];
  const sim::Tet& b = mesh.elements[f];
  for (int i = 0; i < 4; ++i) {
    const std::vector<int32_t>& ring = neighbours.of[a[i]];
    for (int j = 0; j < 4; ++j)
      if (a[i] == b[j] || std::binary_search(ring.begin(), ring.end(), b[j])) return true;
  }
  return false;
}

}  // namespace fracture::collide
