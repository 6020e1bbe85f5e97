#include "collide/boundary.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>

namespace fracture::collide {

MeshBoundary meshBoundary(const sim::TetMesh& m) {
  struct Face {
    std::array<int32_t, 3> key;  // sorted node ids
    int32_t element;
    int8_t local;
  };
  std::vector<Face> faces;
  faces.reserve(4 * m.elementCount());
  for (std::size_t e = 0; e < m.elementCount(); ++e)
    for (int f = 0; f < 4; ++f) {
      std::array<int32_t, 3> k;
      for (int i = 0; i < 3; ++i) k[i] = m.elements[e][sim::kTetFaces[f][i]];
      std::sort(k.begin(), k.end());
      faces.push_back({k, int32_t(e), int8_t(f)});
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.key != b.key ? a.key < b.key : a.element < b.element;
  });
  std::vector<uint8_t> onBoundary(m.elementCount(), 0);
  std::vector<double> area(m.nodeCount(), 0.0);
  std::vector<uint8_t> boundaryNode(m.nodeCount(), 0);
  std::vector<std::array<int32_t, 3>> boundaryFaces;
  for (std::size_t i = 0; i < faces.size();) {
    std::size_t j = i + 1;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i == 1) {
      const auto& k = faces[i].key;
      const sim::Tet& t = m.elements[faces[i].element];
      const auto& local = sim::kTetFaces[faces[i].local];
      boundaryFaces.push_back({t[local[0]], t[local[1]], t[local[2]]});
      onBoundary[faces[i].element] |= uint8_t(1u << faces[i].local);
      const double a = 0.5 * (m.material[k[1]] - m.material[k[0]]).cross(m.material[k[2]] - m.material[k[0]]).norm();
      for (int32_t n : k) {
        area[n] += a / 3.0;
        boundaryNode[n] = 1;
      }
    }
    i = j;
  }
  MeshBoundary out;
  out.faceMask = onBoundary;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const sim::Tet& t = m.elements[e];
    if (boundaryNode[t[0]] || boundaryNode[t[1]] || boundaryNode[t[2]] || boundaryNode[t[3]])
      out.elements.push_back(int32_t(e));
  }
  out.nodeIndex.assign(m.nodeCount(), -1);
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (boundaryNode[n]) {
      out.nodeIndex[n] = int32_t(out.nodes.size());
      out.nodes.push_back(int32_t(n));
      out.nodeArea.push_back(area[n]);
    }
  out.faces = std::move(boundaryFaces);
  return out;
}

void nodeAreaNormals(const sim::TetMesh& m, const MeshBoundary& boundary, std::vector<sim::Vec3>& out) {
  out.assign(boundary.nodes.size(), sim::Vec3::Zero());
  for (const auto& f : boundary.faces) {
    const sim::Vec3 n = (m.world[f[1]] - m.world[f[0]]).cross(m.world[f[2]] - m.world[f[0]]) / 6.0;  // area / 3
    for (int32_t v : f) out[boundary.nodeIndex[v]] += n;
  }
}

}  // namespace fracture::collide
