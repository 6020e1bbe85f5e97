// Renumbering for locality (sim/mesh_order.hpp): a permutation that keeps every element
// (orientation included), is deterministic, brings elements' nodes closer in index, and
// leaves the forces the same up to rounding of the changed summation order.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "sim/internal_force.hpp"
#include "sim/mesh_order.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

struct Raw {
  std::vector<Vec3> nodes;
  std::vector<Tet> elements;
};

// A jittered grid, shuffled: the worst numbering a mesher could hand over.
Raw shuffledGrid() {
  testing::GridSpec g;
  g.nx = 6, g.ny = 4, g.nz = 3;
  g.jitter = 0.2;
  const TetMesh m = testing::buildGridMesh(g, testing::testMaterial(1e6, 0.3, 1000, 1.0));
  std::mt19937 rng(1);
  std::vector<int32_t> perm(m.nodeCount());
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  Raw r;
  r.nodes.resize(m.nodeCount());
  for (std::size_t i = 0; i < perm.size(); ++i) r.nodes[perm[i]] = m.material[i];
  r.elements = m.elements;
  for (Tet& t : r.elements)
    for (int32_t& v : t) v = perm[v];
  std::shuffle(r.elements.begin(), r.elements.end(), rng);
  return r;
}

double meanIndexSpread(const Raw& r) {
  double s = 0;
  for (const Tet& t : r.elements) s += *std::max_element(t.begin(), t.end()) - *std::min_element(t.begin(), t.end());
  return s / double(r.elements.size());
}

TetMesh meshOf(const Raw& r, const Material& m) {
  TetMesh mesh;
  for (const Vec3& p : r.nodes) mesh.addNode(p);
  mesh.elements = r.elements;
  mesh.initialize(m);
  return mesh;
}

TEST(MeshOrder, IsAPermutationKeepingEveryElementAndItsOrientation) {
  const Raw before = shuffledGrid();
  Raw after = before;
  const std::vector<int32_t> newFromOld = reorderForLocality(after.nodes, after.elements);
  ASSERT_EQ(after.nodes.size(), before.nodes.size());
  std::vector<int32_t> sorted = newFromOld;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], int32_t(i));
  for (std::size_t n = 0; n < before.nodes.size(); ++n) EXPECT_EQ(after.nodes[newFromOld[n]], before.nodes[n]);
  // The same elements with the same corner order (so the same signed volumes).
  std::multiset<Tet> expected, got(after.elements.begin(), after.elements.end());
  for (Tet t : before.elements) {
    for (int32_t& v : t) v = newFromOld[v];
    expected.insert(t);
  }
  EXPECT_EQ(expected, got);
  for (const Tet& t : after.elements)
    EXPECT_GT(signedVolume(after.nodes[t[0]], after.nodes[t[1]], after.nodes[t[2]], after.nodes[t[3]]), 0);
}

TEST(MeshOrder, IsDeterministicAndBringsElementNodesTogether) {
  const Raw before = shuffledGrid();
  Raw a = before, b = before;
  reorderForLocality(a.nodes, a.elements);
  reorderForLocality(b.nodes, b.elements);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.elements, b.elements);
  // Shuffled, an element's nodes lie about a third of the node count apart; along the
  // curve a few rows of the grid (measured: 4x closer here; 2x is a loose floor).
  EXPECT_LT(meanIndexSpread(a), 0.5 * meanIndexSpread(before));
}

TEST(MeshOrder, ForcesAreThePermutedForcesUpToRounding) {
  const Material m = testing::testMaterial(1e6, 0.3, 1000, 1.0);
  const Raw before = shuffledGrid();
  Raw after = before;
  const std::vector<int32_t> newFromOld = reorderForLocality(after.nodes, after.elements);
  TetMesh m0 = meshOf(before, m), m1 = meshOf(after, m);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (std::size_t n = 0; n < m0.nodeCount(); ++n) {
    m0.world[n] += Vec3(u(rng), u(rng), u(rng));
    m1.world[newFromOld[n]] = m0.world[n];
  }
  ForceScratch s0, s1;
  std::vector<Vec3> f0(m0.nodeCount(), Vec3::Zero()), f1(m1.nodeCount(), Vec3::Zero());
  addInternalForces(m0, m, s0, f0);
  addInternalForces(m1, m, s1, f1);
  double scale = 0;
  for (const Vec3& f : f0) scale = std::max(scale, f.norm());
  ASSERT_GT(scale, 0);
  // Only the order of the per-node sums differs: a few ulp of the largest force.
  for (std::size_t n = 0; n < m0.nodeCount(); ++n) EXPECT_LE((f1[newFromOld[n]] - f0[n]).norm(), 1e-12 * scale);
}

}  // namespace
}  // namespace fracture::sim
