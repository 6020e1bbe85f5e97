#include "sim/mesh_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fracture::sim {

namespace {

// Spreads the low 21 bits of x so that two zero bits follow each.
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffull;
  x = (x | x << 16) & 0x1f0000ff0000ffull;
  x = (x | x << 8) & 0x100f00f00f00f00full;
  x = (x | x << 4) & 0x10c30c30c30c30c3ull;
  x = (x | x << 2) & 0x1249249249249249ull;
  return x;
}

struct Grid {
  Vec3 lo, scale;
  std::uint64_t code(const Vec3& p) const {
    std::uint64_t c = 0;
    for (int a = 0; a < 3; ++a) {
      const double t = std::clamp((p[a] - lo[a]) * scale[a], 0.0, double((1 << 21) - 1));
      c |= spreadBits(static_cast<std::uint64_t>(t)) << a;
    }
    return c;
  }
};

// The permutation that sorts `codes` (ties by index: a total order, so deterministic).
std::vector<int32_t> sortedOrder(const std::vector<std::uint64_t>& codes) {
  std::vector<int32_t> order(codes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int32_t a, int32_t b) { return codes[a] != codes[b] ? codes[a] < codes[b] : a < b; });
  return order;
}

}  // namespace

std::vector<int32_t> reorderForLocality(std::vector<Vec3>& nodes, std::vector<Tet>& elements) {
  const std::size_t nn = nodes.size();
  std::vector<int32_t> newFromOld(nn);
  if (nn == 0) return newFromOld;
  Vec3 lo = nodes[0], hi = nodes[0];
  for (const Vec3& p : nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // One cubic cell size for all axes, so the curve follows the shape's proportions.
  const double extent = std::max((hi - lo).maxCoeff(), 1e-300);
  const double s = double((1 << 21) - 1) / extent;
  const Grid grid{lo, Vec3(s, s, s)};

  std::vector<std::uint64_t> codes(nn);
  for (std::size_t n = 0; n < nn; ++n) codes[n] = grid.code(nodes[n]);
  const std::vector<int32_t> nodeOrder = sortedOrder(codes);  // old index at each new position
  std::vector<Vec3> permuted(nn);
  for (std::size_t k = 0; k < nn; ++k) {
    permuted[k] = nodes[nodeOrder[k]];
    newFromOld[nodeOrder[k]] = static_cast<int32_t>(k);
  }
  nodes.swap(permuted);

  codes.resize(elements.size());
  for (std::size_t e = 0; e < elements.size(); ++e) {
    Tet& t = elements[e];
    for (int32_t& v : t) v = newFromOld[v];  // corner order kept: orientation unchanged
    codes[e] = grid.code(0.25 * (nodes[t[0]] + nodes[t[1]] + nodes[t[2]] + nodes[t[3]]));
  }
  const std::vector<int32_t> elementOrder = sortedOrder(codes);
  std::vector<Tet> reordered(elements.size());
  for (std::size_t k = 0; k < elements.size(); ++k) reordered[k] = elements[elementOrder[k]];
  elements.swap(reordered);
  return newFromOld;
}

}  // namespace fracture::sim
