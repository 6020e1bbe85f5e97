#pragma once
// Disjoint sets over 0..n-1 as a parent array (std::iota to start): fragments of a mesh
// and the face-connected groups around a node. The smaller index becomes the root, so
// labels numbered by first appearance do not depend on the order of the unions.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace fracture::sim {

inline int32_t findRoot(std::vector<int32_t>& parent, int32_t x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];  // path halving
    x = parent[x];
  }
  return x;
}

inline void unite(std::vector<int32_t>& parent, int32_t a, int32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

}  // namespace fracture::sim
