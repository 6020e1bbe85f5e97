// The mesh invariant checker reports each kind of damage, and fragments are counted
// and measured.
#include <gtest/gtest.h>

#include "sim/fragments.hpp"
#include "sim/mesh_invariants.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

struct Block {
  Material material = testing::testMaterial(1e7, 0.25, 1000, 1.0);
  TetMesh mesh;
  MeshReference reference;
  Block() {
    GridSpec g;
    g.nx = g.ny = g.nz = 2;
    g.jitter = 0.2;
    mesh = testing::buildGridMesh(g, material);
    reference = referenceOf(mesh, material.density);
  }
  bool reports(const std::string& word) const {
    for (const std::string& v : checkMeshInvariants(mesh, reference))
      if (v.find(word) != std::string::npos) return true;
    return false;
  }
};

TEST(MeshInvariants, HoldOnAFreshMesh) {
  Block b;
  EXPECT_TRUE(checkMeshInvariants(b.mesh, b.reference).empty());
}

TEST(MeshInvariants, ReportEachKindOfDamage) {
  {
    Block b;  // an inverted element
    std::swap(b.mesh.elements[3][0], b.mesh.elements[3][1]);
    b.mesh.buildIncidence();
    EXPECT_TRUE(b.reports("material volume"));
  }
  {
    Block b;  // a lost element: volume and mass no longer add up
    b.mesh.elements.pop_back();
    b.mesh.volume.pop_back();
    b.mesh.beta.pop_back();
    b.mesh.omegaSqBound.pop_back();
    b.mesh.originalFaces.pop_back();
    b.mesh.buildIncidence();
    EXPECT_TRUE(b.reports("total volume"));
    EXPECT_TRUE(b.reports("has mass"));
  }
  {
    Block b;  // a stale mass: conserved totals catch it at 1e-12
    b.mesh.mass[0] *= 1 + 1e-9;
    EXPECT_TRUE(b.reports("total mass"));
  }
  {
    Block b;  // an orphan node
    b.mesh.addNode(Vec3(5, 5, 5));
    b.mesh.buildIncidence();
    EXPECT_TRUE(b.reports("belongs to no element"));
  }
  {
    Block b;  // an interior face flagged as original surface
    for (std::size_t e = 0; e < b.mesh.elementCount(); ++e) b.mesh.originalFaces[e] = 0xF;
    EXPECT_TRUE(b.reports("interior but flagged"));
  }
  {
    Block b;  // a stale incidence
    std::swap(b.mesh.incidence[0], b.mesh.incidence[1]);
    EXPECT_TRUE(b.reports("incidence"));
  }
  {
    Block b;  // a NaN position
    b.mesh.world[2].x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(b.reports("non-finite"));
  }
  {
    Block b;  // an element above the floor no longer
    b.reference.volumeFloor = 1.0;  // m^3, larger than the whole block
    EXPECT_TRUE(b.reports("floor"));
  }
}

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
