#pragma once
// A triangle face named by its three node indices in ascending order, so the two
// elements sharing it produce the same key; with a hash for unordered containers.
#include <algorithm>
#include <array>
#include <cstdint>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

using FaceKey = std::array<int32_t, 3>;

// Local face f of element t (the face opposite local node f).
inline FaceKey faceKey(const Tet& t, int f) {
  FaceKey k = {t[kTetFaces[f][0]], t[kTetFaces[f][1]], t[kTetFaces[f][2]]};
  std::sort(k.begin(), k.end());
  return k;
}

struct FaceKeyHash {
  std::size_t operator()(const FaceKey& k) const {
    std::size_t h = 1469598103934665603ull;  // FNV-1a over the three indices
    for (int32_t v : k) h = (h ^ static_cast<uint32_t>(v)) * 1099511628211ull;
    return h;
  }
};

}  // namespace fracture::sim
