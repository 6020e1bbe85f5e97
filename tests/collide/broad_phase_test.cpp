// FCL candidate pairs against the brute-force reference (collide/broad_phase.hpp), and
// the boundary extraction (collide/boundary.hpp).
#include "collide/broad_phase.hpp"

#include <gtest/gtest.h>

#include "collide/boundary.hpp"
#include "collide/contact_scenes.hpp"
#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;

TEST(MeshBoundary, CubeMeshHasOnlyItsSurfaceElements) {
  // 3x3x3 cubes of six tets: the centre cube's tets have no boundary face; elements
  // listed must touch the surface, and the boundary's area and node count are known.
  const sim::Material mat = test::testMaterial();
  const sim::TetMesh m = test::boxMesh(3, 3, 3, Vec3(1, 1, 1), mat);
  const MeshBoundary b = meshBoundary(m);
  // Boundary area is the cube's surface, 6 m^2; each face's area split in three thirds sums
  // back to it up to rounding of ~100 terms (1e-12 relative).
  double area = 0;
  for (double a : b.nodeArea) area += a;
  EXPECT_NEAR(area, 6.0, 1e-12);
  // Boundary nodes: 4^3 - 2^3 interior = 56, exactly.
  EXPECT_EQ(b.nodes.size(), 56u);
  // Every element listed has a vertex on the surface; the six tets of the centre cube
  // (all vertices at 1/3 or 2/3) are never listed.
  for (int32_t e : b.elements) {
    bool surface = false;
    for (int32_t n : m.elements[e]) {
      const Vec3& x = m.material[n];
      surface = surface || (x.array().abs() < 1e-12).any() || ((x.array() - 1).abs() < 1e-12).any();
    }
    EXPECT_TRUE(surface) << e;
  }
  EXPECT_LT(b.elements.size(), m.elementCount());
}

TEST(FclBroadPhase, CandidatesEqualBruteForceOnRandomConfigurations) {
  // Random placements of three small bodies (one with self contact), each then jittered
  // node by node so element boxes are irregular; checked on the first build and after
  // the nodes move (the update path that refits the trees). Set equality is exact:
  // both test the same inclusive box overlap on the same doubles.
  const sim::Material mat = test::testMaterial();
  testing::Random random(2026);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<sim::Body> bodies;
    for (int b = 0; b < 3; ++b) {
      const Vec3 origin = random.point(0.12);
      bodies.push_back(testing::blockBody("b" + std::to_string(b), 2 + b, 2, 3, Vec3(0.2, 0.15, 0.25), mat,
                                          origin, Vec3::Zero(), random.rotation()));
    }
    BroadPhaseInput input;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      input.elements.push_back(meshBoundary(bodies[b].mesh).elements);
      input.selfContact.push_back(b == 1);
    }
    FclBroadPhase fcl;
    const double margin = random.uniform(0.0, 0.02);
    for (int move = 0; move < 3; ++move) {
      for (sim::Body& b : bodies)
        for (Vec3& x : b.mesh.world) x += random.point(0.02);
      const auto expected = bruteForcePairs(bodies, input, margin);
      const auto found = fcl.findPairs(bodies, input, margin);
      ASSERT_FALSE(expected.empty());  // the bodies are placed to overlap
      EXPECT_EQ(found, expected) << "trial " << trial << " move " << move;
    }
  }
}

TEST(FclBroadPhase, SkipsPairsSharingANodeAndSelfPairsWhenOff) {
  const sim::Material mat = test::testMaterial();
  std::vector<sim::Body> bodies;
  bodies.push_back(testing::blockBody("a", 2, 2, 2, Vec3(1, 1, 1), mat, Vec3::Zero()));
  BroadPhaseInput input{{meshBoundary(bodies[0].mesh).elements}, {1}};
  FclBroadPhase fcl;
  for (const CandidatePair& p : fcl.findPairs(bodies, input, 0.01))
    EXPECT_FALSE(shareNode(bodies[0].mesh, p.a.element, p.b.element));
  input.selfContact[0] = 0;
  EXPECT_TRUE(fcl.findPairs(bodies, input, 0.01).empty());
}

}  // namespace
}  // namespace fracture::collide
