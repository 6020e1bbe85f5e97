#include "sim/surface.hpp"

#include <algorithm>
#include <unordered_map>

#include "sim/face_key.hpp"

namespace fracture::sim {


std::vector<BoundaryFace> boundaryFaces(const TetMesh& mesh) {
  std::unordered_map<FaceKey, int, FaceKeyHash> count;
  count.reserve(mesh.elementCount() * 4);
  auto key = [&](std::size_t e, int f) { return faceKey(mesh.elements[e], f); };
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f) ++count[key(e, f)];
  std::vector<BoundaryFace> out;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f)
      if (count[key(e, f)] == 1) {
        const Tet& t = mesh.elements[e];
        const bool original = e < mesh.originalFaces.size() && (mesh.originalFaces[e] >> f) & 1u;
        out.push_back({{t[kTetFaces[f][0]], t[kTetFaces[f][1]], t[kTetFaces[f][2]]}, int32_t(e), !original});
      }
  return out;
}

}  // namespace fracture::sim
