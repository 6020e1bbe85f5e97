// The mesh invariant checker reports each kind of damage.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace fracture::sim
