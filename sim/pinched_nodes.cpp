#include "sim/pinched_nodes.hpp"

#include <algorithm>
#include <numeric>
#include <queue>

#include "sim/union_find.hpp"

namespace fracture::sim {

namespace {

// The node's elements (ascending) and a group label per element, groups numbered in
// order of their lowest element. Returns the number of groups.
int labelStar(const TetMesh& mesh, int32_t node, std::vector<int32_t>& star, std::vector<int32_t>& label) {
  star.clear();
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k)
    star.push_back(mesh.incidence[k] / 4);
  const int32_t d = static_cast<int32_t>(star.size());
  std::vector<int32_t> parent(d);
  std::iota(parent.begin(), parent.end(), 0);
  for (int32_t i = 0; i < d; ++i)
    for (int32_t j = i + 1; j < d; ++j) {
      const Tet& a = mesh.elements[star[i]];
      const Tet& b = mesh.elements[star[j]];
      int shared = 0;
      for (int32_t u : a) shared += std::count(b.begin(), b.end(), u) > 0;
      if (shared >= 3) unite(parent, i, j);  // a face: three shared nodes, the node among them
    }
  label.assign(d, -1);
  std::vector<int32_t> groupOfRoot(d, -1);
  int groups = 0;
  for (int32_t i = 0; i < d; ++i) {
    const int32_t r = findRoot(parent, i);
    if (groupOfRoot[r] < 0) groupOfRoot[r] = groups++;
    label[i] = groupOfRoot[r];
  }
  return groups;
}

}  // namespace

int starGroups(const TetMesh& mesh, int32_t node) {
  std::vector<int32_t> star, label;
  return labelStar(mesh, node, star, label);
}

PinchSeparation separatePinchedNodes(TetMesh& mesh, const Materials& material, std::vector<int32_t> candidates) {
  PinchSeparation out;
  // Smallest node first, each node queued at most once at a time: the result does not
  // depend on the order of `candidates`.
  std::priority_queue<int32_t, std::vector<int32_t>, std::greater<int32_t>> queue;
  std::vector<uint8_t> queued(mesh.nodeCount(), 0);
  auto push = [&](int32_t v) {
    if (static_cast<std::size_t>(v) >= queued.size()) queued.resize(v + 1, 0);
    if (!queued[v]) {
      queued[v] = 1;
      queue.push(v);
    }
  };
  for (int32_t v : candidates) push(v);

  std::vector<int32_t> star, label, changed, oldNodes, massNodes;
  while (!queue.empty()) {
    const int32_t node = queue.top();
    queue.pop();
    queued[node] = 0;
    const int groups = labelStar(mesh, node, star, label);
    if (groups < 2) continue;
    ++out.separatedNodes;
    // Group 0 keeps the node; each other group gets a copy (same material and world
    // position, velocity and pin), so no element's shape or force changes.
    std::vector<int32_t> copyOf(groups, node);
    massNodes.assign(1, node);
    for (int g = 1; g < groups; ++g) {
      mesh.material.push_back(Vec3(mesh.material[node]));
      mesh.world.push_back(Vec3(mesh.world[node]));
      mesh.velocity.push_back(Vec3(mesh.velocity[node]));
      mesh.mass.push_back(0.0);
      mesh.fixed.push_back(mesh.fixed[node]);
      copyOf[g] = static_cast<int32_t>(mesh.nodeCount() - 1);
      out.newNodes.push_back(copyOf[g]);
      massNodes.push_back(copyOf[g]);
    }
    changed.clear();
    oldNodes.clear();
    for (std::size_t i = 0; i < star.size(); ++i) {
      if (label[i] == 0) continue;
      const int32_t e = star[i];
      for (int32_t v : mesh.elements[e]) oldNodes.push_back(v);
      for (int32_t& v : mesh.elements[e])
        if (v == node) v = copyOf[label[i]];
      mesh.noteElementChanged(e);
      changed.push_back(e);
      out.touchedElements.push_back(e);
    }
    mesh.updateIncidence(changed, oldNodes);  // `changed` is ascending: star is
    for (int32_t v : massNodes) {  // the node and its copies
      mesh.mass[v] = mesh.lumpedMass(v, material);
      out.touchedNodes.push_back(v);
    }
    // A neighbour that shared only an edge through this node with another group is
    // pinched now; test every node of the rewritten elements.
    for (int32_t e : changed)
      for (int32_t v : mesh.elements[e]) push(v);
  }
  auto sortUnique = [](std::vector<int32_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  sortUnique(out.newNodes);
  sortUnique(out.touchedElements);
  sortUnique(out.touchedNodes);
  return out;
}

}  // namespace fracture::sim
