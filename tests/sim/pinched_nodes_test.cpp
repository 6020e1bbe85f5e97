// Pinched nodes (sim/pinched_nodes.hpp): a node whose elements share no face through it
// gets one copy per face-connected group; nothing else about the mesh changes.
#include <gtest/gtest.h>

#include <algorithm>

#include "sim/fragments.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/pinched_nodes.hpp"
#include "sim/remesh.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

Material pinchMaterial() { return testing::testMaterial(1e7, 0.25, 1000, 1.0); }

testing::GridSpec jitteredCube(int n, double jitter, unsigned seed) {
  testing::GridSpec g;
  g.nx = g.ny = g.nz = n;
  g.jitter = jitter;
  g.seed = seed;
  return g;
}

// Two unit tets on opposite sides of the origin sharing their first `shared` corners
// (the origin, then the x and y axis points): they touch at a vertex (1), along an
// edge (2) or across a face (3).
TetMesh twoTets(int shared, const Material& m) {
  TetMesh mesh;
  const Vec3 a[4] = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  for (const Vec3& p : a) mesh.addNode(p);
  mesh.elements.push_back({0, 1, 2, 3});
  Tet second{};
  for (int c = 0; c < 4; ++c) second[c] = c < shared ? c : mesh.addNode(-a[c]);
  mesh.elements.push_back(second);
  // Orient the second element positively.
  auto vol = [&](const Tet& t) {
    return signedVolume(mesh.material[t[0]], mesh.material[t[1]], mesh.material[t[2]], mesh.material[t[3]]);
  };
  if (vol(mesh.elements[1]) < 0) std::swap(mesh.elements[1][2], mesh.elements[1][3]);
  mesh.initialize(m);
  return mesh;
}

TEST(PinchedNodes, EveryNodeOfAMeshedBlockHasOneFaceConnectedStar) {
  const Material m = pinchMaterial();
  const TetMesh mesh = testing::buildGridMesh(jitteredCube(4, 0.2, 3), m);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) ASSERT_EQ(starGroups(mesh, int32_t(n)), 1) << "node " << n;
}

TEST(PinchedNodes, TetsMeetingAtAVertexOrAnEdgeSeparateAndAFaceDoesNot) {
  const Material m = pinchMaterial();
  for (int shared = 1; shared <= 3; ++shared) {
    TetMesh mesh = twoTets(shared, m);
    ASSERT_GT(mesh.volume[1], 0) << shared;
    ASSERT_EQ(fragments(mesh).size(), 1u);
    const std::size_t nodesBefore = mesh.nodeCount();
    const double massBefore = mesh.totalMass();
    const MeshReference ref = referenceOf(mesh, m.density);
    EXPECT_EQ(starGroups(mesh, 0), shared < 3 ? 2 : 1) << shared;
    // Only node 0 is offered: across an edge, its partner is found through the rewrite.
    const PinchSeparation sep = separatePinchedNodes(mesh, m, {0});
    const int expected = shared < 3 ? shared : 0;  // every shared node of a vertex or an edge
    EXPECT_EQ(sep.separatedNodes, expected) << shared;
    EXPECT_EQ(mesh.nodeCount(), nodesBefore + std::size_t(expected)) << shared;
    EXPECT_EQ(fragments(mesh).size(), shared < 3 ? 2u : 1u) << shared;
    // Mass is redistributed, never made (exact: the same terms are summed).
    EXPECT_NEAR(mesh.totalMass(), massBefore, 1e-12 * massBefore) << shared;
    EXPECT_TRUE(checkMeshInvariants(mesh, ref).empty()) << shared;
    for (std::size_t n = nodesBefore; n < mesh.nodeCount(); ++n) {
      // A copy sits where its original is: positions and velocities are unchanged.
      const int32_t original = int32_t(n - nodesBefore);
      EXPECT_EQ(mesh.world[n], mesh.world[original]);
      EXPECT_EQ(mesh.material[n], mesh.material[original]);
    }
  }
}

// Splitting every node near the block's mid-plane, three times over, shreds that band
// and leaves its pieces held at isolated nodes and edges (284 pinched nodes, 1 fragment:
// the pinches fracture makes); separating them leaves no pinched node, the pieces apart
// (48 fragments) and the invariants.
TEST(PinchedNodes, SeparationAfterACutLeavesNoPinchedNodeAndKeepsTheInvariants) {
  const Material m = pinchMaterial();
  const testing::GridSpec g = jitteredCube(5, 0.25, 11);
  TetMesh mesh = testing::buildGridMesh(g, m);
  const MeshReference ref = referenceOf(mesh, m.density);
  double zMid = 0;
  for (const Vec3& x : mesh.world) zMid += x.z();
  zMid /= double(mesh.nodeCount());
  RemeshSettings settings;
  settings.minVolumeFraction = 0.05;
  for (int pass = 0; pass < 3; ++pass)
    for (int32_t n = 0; n < int32_t(mesh.nodeCount()); ++n)
      if (std::abs(mesh.world[n].z() - zMid) < 0.6 * g.h) splitNode(mesh, m, n, Vec3::UnitZ(), settings);
  std::vector<int32_t> all(mesh.nodeCount());
  int pinchedBefore = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    all[n] = int32_t(n);
    pinchedBefore += starGroups(mesh, int32_t(n)) > 1;
  }
  const std::size_t fragmentsBefore = fragments(mesh).size();
  std::reverse(all.begin(), all.end());  // the order offered does not matter
  TetMesh copy = mesh;
  const PinchSeparation sep = separatePinchedNodes(mesh, m, all);
  std::sort(all.begin(), all.end());
  separatePinchedNodes(copy, m, all);
  EXPECT_EQ(copy.elements, mesh.elements);
  EXPECT_EQ(sep.separatedNodes, pinchedBefore);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) ASSERT_LE(starGroups(mesh, int32_t(n)), 1) << "node " << n;
  EXPECT_GE(fragments(mesh).size(), std::max<std::size_t>(fragmentsBefore, 2));  // the cut runs through
  const std::vector<std::string> bad = checkMeshInvariants(mesh, ref);
  EXPECT_TRUE(bad.empty()) << (bad.empty() ? "" : bad.front());
}

}  // namespace
}  // namespace fracture::sim
