#include "sim/surface.hpp"

#include <algorithm>
#include <unordered_map>

namespace fracture::sim {

namespace {

struct FaceKeyHash {
  std::size_t operator()(const std::array<int32_t, 3>& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int32_t v : k) h = (h ^ static_cast<uint32_t>(v)) * 1099511628211ull;
    return h;
  }
};

}  // namespace

std::vector<BoundaryFace> boundaryFaces(const TetMesh& mesh) {
  std::unordered_map<std::array<int32_t, 3>, int, FaceKeyHash> count;
  count.reserve(mesh.elementCount() * 4);
  auto key = [&](std::size_t e, int f) {
    std::array<int32_t, 3> k = {mesh.elements[e][kTetFaces[f][0]], mesh.elements[e][kTetFaces[f][1]],
                                mesh.elements[e][kTetFaces[f][2]]};
    std::sort(k.begin(), k.end());
    return k;
  };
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
