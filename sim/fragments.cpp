#include "sim/fragments.hpp"

#include <algorithm>
#include <numeric>

#include "sim/union_find.hpp"

namespace fracture::sim {

std::vector<Fragment> fragments(const TetMesh& mesh, std::vector<int32_t>* componentOf) {
  const std::size_t ne = mesh.elementCount(), nn = mesh.nodeCount();
  // Union-find over nodes: every element joins its four nodes.
  std::vector<int32_t> parent(nn);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Tet& t : mesh.elements)
    for (int c = 1; c < 4; ++c) unite(parent, t[0], t[c]);
  // Number components in order of first appearance over elements.
  std::vector<int32_t> label(nn, -1);
  std::vector<Fragment> out;
  std::vector<int32_t> elementLabel(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const int32_t root = findRoot(parent, mesh.elements[e][0]);
    if (label[root] < 0) {
      label[root] = static_cast<int32_t>(out.size());
      out.emplace_back();
    }
    Fragment& f = out[label[root]];
    ++f.elements;
    f.volume += mesh.volume[e];
    elementLabel[e] = label[root];
  }
  for (std::size_t n = 0; n < nn; ++n) {
    const int32_t l = label[findRoot(parent, static_cast<int32_t>(n))];
    if (l < 0) continue;  // a node no element references
    ++out[l].nodes;
    out[l].mass += mesh.mass[n];
  }
  if (componentOf) *componentOf = std::move(elementLabel);
  return out;
}

FragmentSummary summarizeFragments(std::span<const Body> bodies) {
  FragmentSummary s;
  bool any = false;
  for (const Body& b : bodies) {
    const std::vector<Fragment> f = fragments(b.mesh);
    s.perBody.push_back(f.size());
    s.count += f.size();
    for (const Fragment& x : f) {
      s.largestVolume = std::max(s.largestVolume, x.volume);
      s.smallestVolume = any ? std::min(s.smallestVolume, x.volume) : x.volume;
      any = true;
    }
  }
  return s;
}

}  // namespace fracture::sim
