// The boundary as closed 2-manifolds (sim/surface.hpp) on a mesh built to have the case
// crack fronts leave where they meet the outer surface: two wedges of solid touching
// along one edge (four boundary faces there), joined to each other above and below it.
#include "sim/surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace fracture::sim;

namespace {

// Edge ab on the z axis; a ring p0..p5 around its middle. Wedges of solid around ab
// fill sectors 0-1 and 3-4; sectors 2 and 5 are empty slots reaching to ab. A ring of
// tetrahedra below a and one above b join the wedges, so neither a nor b is a pinched
// node (their elements are face-connected) and the fracture stage leaves them.
TetMesh touchingWedges() {
  TetMesh m;
  const int32_t a = m.addNode({0, 0, 0}), b = m.addNode({0, 0, 1}), q = m.addNode({0, 0, -1}), r = m.addNode({0, 0, 2});
  std::vector<int32_t> p;
  for (int i = 0; i < 6; ++i) p.push_back(m.addNode({std::cos(i * M_PI / 3), std::sin(i * M_PI / 3), 0.5}));
  auto add = [&](Tet t) {
    const Vec3 &x0 = m.material[t[0]], &x1 = m.material[t[1]], &x2 = m.material[t[2]], &x3 = m.material[t[3]];
    if ((x1 - x0).cross(x2 - x0).dot(x3 - x0) < 0) std::swap(t[2], t[3]);
    m.elements.push_back(t);
  };
  for (int i : {0, 1, 3, 4}) add({a, b, p[i], p[(i + 1) % 6]});
  for (int i = 0; i < 6; ++i) add({a, p[i], p[(i + 1) % 6], q});
  for (int i = 0; i < 6; ++i) add({b, p[i], p[(i + 1) % 6], r});
  return m;
}

struct Topology {
  int edgesNotInTwoFaces = 0, unpairedDirectedEdges = 0, verticesWithSeveralFans = 0;
};

Topology topology(const std::vector<std::array<int32_t, 3>>& triangles) {
  std::map<std::pair<int32_t, int32_t>, int> directed, undirected;
  std::map<int32_t, std::map<int32_t, int32_t>> ring;  // vertex -> (next corner -> the one after)
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const int32_t u = t[k], v = t[(k + 1) % 3];
      ++directed[{u, v}];
      ++undirected[{std::min(u, v), std::max(u, v)}];
      ring[u][v] = t[(k + 2) % 3];
    }
  Topology out;
  for (const auto& [e, n] : undirected) out.edgesNotInTwoFaces += n != 2;
  for (const auto& [e, n] : directed) out.unpairedDirectedEdges += n != 1 || directed.count({e.second, e.first}) != 1;
  for (const auto& [v, next] : ring) {
    std::size_t steps = 0;
    int32_t at = next.begin()->first;
    while (steps <= next.size() && next.count(at)) {
      at = next.at(at);
      ++steps;
      if (at == next.begin()->first) break;
    }
    out.verticesWithSeveralFans += steps != next.size();
  }
  return out;
}

}  // namespace

TEST(ManifoldSurface, TouchingWedgesBecomeClosedTwoManifold) {
  const TetMesh m = touchingWedges();
  std::vector<std::array<int32_t, 3>> byNode;
  for (const BoundaryFace& f : boundaryFaces(m)) byNode.push_back(f.nodes);
  const Topology before = topology(byNode);
  // ab, and the outer edges p2p3 and p5p0 where the slots meet the rings above and below:
  // four faces each.
  EXPECT_EQ(before.edgesNotInTwoFaces, 3);

  const ManifoldSurface s = manifoldSurface(m);
  ASSERT_EQ(s.corners.size(), byNode.size());
  const Topology after = topology(s.corners);
  EXPECT_EQ(after.edgesNotInTwoFaces, 0);
  EXPECT_EQ(after.unpairedDirectedEdges, 0);
  EXPECT_EQ(after.verticesWithSeveralFans, 0);
  // The ends of those edges are two vertices each (a, b, p0, p2, p3, p5: one per side
  // of the touching), every other node one.
  std::map<int32_t, int> copies;
  for (int32_t n : s.vertexNode) ++copies[n];
  const std::map<int32_t, int> expected = {{0, 2}, {1, 2}, {2, 1}, {3, 1}, {4, 2}, {5, 1},
                                           {6, 2}, {7, 2}, {8, 1}, {9, 2}};
  EXPECT_EQ(copies, expected);
  // Every corner keeps its node and the face its winding.
  for (std::size_t f = 0; f < s.faces.size(); ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.vertexNode[s.corners[f][k]], s.faces[f].nodes[k]);
}

// A closed surface without such edges keeps one vertex per node.
TEST(ManifoldSurface, OrdinaryBoundaryKeepsOneVertexPerNode) {
  TetMesh m = touchingWedges();
  // Fill the slots: a solid without touching edges.
  for (int i : {2, 5}) {
    Tet t = {0, 1, 4 + i, 4 + (i + 1) % 6};
    const Vec3 &x0 = m.material[t[0]], &x1 = m.material[t[1]], &x2 = m.material[t[2]], &x3 = m.material[t[3]];
    if ((x1 - x0).cross(x2 - x0).dot(x3 - x0) < 0) std::swap(t[2], t[3]);
    m.elements.push_back(t);
  }
  const ManifoldSurface s = manifoldSurface(m);
  EXPECT_EQ(topology(s.corners).edgesNotInTwoFaces, 0);
  EXPECT_EQ(topology(s.corners).verticesWithSeveralFans, 0);
  std::map<int32_t, int> copies;
  for (int32_t n : s.vertexNode) ++copies[n];
  for (const auto& [n, c] : copies) EXPECT_EQ(c, 1) << "node " << n;
}
