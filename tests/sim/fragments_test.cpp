// Fragments are counted and measured.
#include <gtest/gtest.h>

#include "sim/fragments.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

TEST(Fragments, CountsDisconnectedPiecesWithTheirVolumes) {
  const Material m = testing::testMaterial(1e7, 0.25, 1000, 1.0);
  GridSpec g;
  g.nx = 3;
  g.h = 0.1;
  g.keepCube = [](int i, int, int) { return i != 1; };  // two cubes with a gap between
  const TetMesh mesh = testing::buildGridMesh(g, m);
  std::vector<int32_t> component;
  const std::vector<Fragment> f = fragments(mesh, &component);
  ASSERT_EQ(f.size(), 2u);
  for (const Fragment& x : f) {
    EXPECT_EQ(x.elements, 6u);
    EXPECT_EQ(x.nodes, 8u);
    EXPECT_NEAR(x.volume, 1e-3, 1e-15);      // a 0.1 m cube, to rounding
    EXPECT_NEAR(x.mass, 1.0, 1e-12);         // 1000 kg/m^3 of it
  }
  EXPECT_EQ(component.front(), 0);
  EXPECT_EQ(component.back(), 1);
  Body body;
  body.mesh = mesh;
  const FragmentSummary s = summarizeFragments(std::span<const Body>(&body, 1));
  EXPECT_EQ(s.count, 2u);
  EXPECT_NEAR(s.largestVolume, 1e-3, 1e-15);
}

}  // namespace
}  // namespace fracture::sim
