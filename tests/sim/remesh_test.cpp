// Local remeshing at a failing node (docs/method.md sec. 6): locality, exactness of the
// bisection, snapping and the sliver guard, and the mesh invariants after many cuts.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "sim/fragments.hpp"
#include "sim/internal_force.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/remesh.hpp"
#include "sim/surface.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

Material remeshMaterial() { return testing::testMaterial(1e7, 0.25, 1000, 1.0); }

TetMesh jitteredBlock(int n, unsigned seed, const Material& m) {
  GridSpec g;
  g.nx = g.ny = g.nz = n;
  g.jitter = 0.2;
  g.seed = seed;
  g.rotation = testing::arbitraryRotation();
  return testing::buildGridMesh(g, m);
}

// The node nearest the block's centre (an interior node).
int32_t centralNode(const TetMesh& mesh) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& x : mesh.material) c += x;
  c /= double(mesh.nodeCount());
  int32_t best = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    if ((mesh.material[n] - c).norm() < (mesh.material[best] - c).norm()) best = int32_t(n);
  return best;
}

// Material area of boundary faces flagged as original surface.
double originalSurfaceArea(const TetMesh& mesh) {
  double a = 0;
  for (const BoundaryFace& f : boundaryFaces(mesh))
    if (!f.fracture)
      a += 0.5 * (mesh.material[f.nodes[1]] - mesh.material[f.nodes[0]])
                     .cross(mesh.material[f.nodes[2]] - mesh.material[f.nodes[0]])
                     .norm();
  return a;
}

TEST(Remesh, SplitTouchesOnlyTheNodesElementsAndTheirNeighbours) {
  const Material m = remeshMaterial();
  TetMesh mesh = jitteredBlock(5, 2, m);
  const TetMesh before = mesh;
  const int32_t node = centralNode(mesh);
  const std::vector<int32_t> star = elementsOfNode(mesh, node);
  const NodeSplit s = splitNode(mesh, m, node, Vec3(0.2, 0.9, -0.4).normalized());
  ASSERT_TRUE(s.split) << s.reason;
  ASSERT_GT(s.bisections, 0);  // this plane cuts edges, so neighbours are involved

  // Neighbours: elements sharing at least an edge (two nodes) with an element of the node.
  auto isNeighbour = [&](std::size_t e) {
    for (int32_t se : star) {
      int shared = 0;
      for (int32_t a : before.elements[e])
        for (int32_t b : before.elements[se]) shared += a == b;
      if (shared >= 2) return true;
    }
    return false;
  };
  std::size_t changed = 0;
  for (std::size_t e = 0; e < before.elementCount(); ++e) {
    if (mesh.elements[e] == before.elements[e]) {
      EXPECT_EQ(mesh.volume[e], before.volume[e]);  // untouched elements keep their cache exactly
      continue;
    }
    ++changed;
    EXPECT_TRUE(isNeighbour(e)) << "element " << e << " is not next to the split node";
  }
  for (int32_t p : s.parentElements) EXPECT_TRUE(isNeighbour(p)) << "parent " << p;
  // A handful of elements around one node: far below the 750 of the mesh.
  EXPECT_LE(changed, 80u);
  for (std::size_t n = 0; n < before.nodeCount(); ++n) {
    EXPECT_EQ(mesh.world[n], before.world[n]);  // no old node moves
    if (!std::binary_search(s.touchedNodes.begin(), s.touchedNodes.end(), int32_t(n))) {
      EXPECT_EQ(mesh.mass[n], before.mass[n]) << "node " << n;  // only touched nodes get new masses
    }
  }
  MeshReference ref = referenceOf(before, m.density);
  EXPECT_TRUE(checkMeshInvariants(mesh, ref).empty());
}

TEST(Remesh, BisectionLeavesTheDeformationUnchanged) {
  const Material m = remeshMaterial();
  TetMesh mesh = jitteredBlock(4, 5, m);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    mesh.world[n] += 0.002 * Vec3(u(rng), u(rng), u(rng));
    mesh.velocity[n] = Vec3(u(rng), u(rng), u(rng));
  }
  const TetMesh before = mesh;
  const NodeSplit s = splitNode(mesh, m, centralNode(mesh), Vec3(1, 0.3, 0.1).normalized());
  ASSERT_TRUE(s.split) << s.reason;
  for (std::size_t i = 0; i < s.touchedElements.size(); ++i) {
    const Mat3 F = deformationGradient(mesh, s.touchedElements[i]);
    const Mat3 F0 = deformationGradient(before, s.parentElements[i]);
    const Mat3 Fd = deformationRate(mesh, s.touchedElements[i]);
    const Mat3 Fd0 = deformationRate(before, s.parentElements[i]);
    // Linear interpolation on a linear field is exact; 1e-9 covers rounding amplified by
    // the shape gradients of children down to 1% of a parent's volume.
    EXPECT_LE((F - F0).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE((Fd - Fd0).cwiseAbs().maxCoeff(), 1e-9 * Fd0.cwiseAbs().maxCoeff());
  }
}

TEST(Remesh, CrackReachingTheSurfaceTwinsItsEdgeNodes) {
  // A single tetrahedron: every edge's only element contains the failing node 0, so
  // both bisected edges lie on the surface and the element falls into two pieces.
  const Material m = remeshMaterial();
  TetMesh mesh;
  for (const Vec3& c : {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0), Vec3(0, 0, 0.1)}) mesh.addNode(c);
  mesh.elements = {{0, 1, 2, 3}};
  mesh.initialize(m);
  const MeshReference ref = referenceOf(mesh, m.density);
  // Plane through node 0 separating node 1 from nodes 2 and 3: cuts edges 1-2 and 1-3.
  const NodeSplit s = splitNode(mesh, m, 0, Vec3(1, -0.5, -0.5).normalized());
  ASSERT_TRUE(s.split) << s.reason;
  EXPECT_EQ(s.bisections, 2);
  EXPECT_EQ(mesh.elementCount(), 3u);  // one tetrahedron on one side, two on the other
  // Two edge nodes, their two twins, and n-.
  EXPECT_EQ(s.newNodes.size(), 5u);
  EXPECT_TRUE(checkMeshInvariants(mesh, ref).empty());
  const std::vector<Fragment> f = fragments(mesh);
  ASSERT_EQ(f.size(), 2u);
  // Volumes add up to the parent's to rounding (1e-12 relative).
  EXPECT_NEAR(f[0].volume + f[1].volume, ref.totalVolume, 1e-12 * ref.totalVolume);
  int fractureFaces = 0;
  for (const BoundaryFace& b : boundaryFaces(mesh)) fractureFaces += b.fracture;
  EXPECT_EQ(fractureFaces, 2);  // the cut triangle (0, p, q), once from each side
}

TEST(Remesh, InteriorCrackAddsPairedFractureFaces) {
  const Material m = remeshMaterial();
  TetMesh mesh = jitteredBlock(4, 3, m);
  const MeshReference ref = referenceOf(mesh, m.density);
  const NodeSplit s = splitNode(mesh, m, centralNode(mesh), Vec3(0.1, 0.2, 1).normalized());
  ASSERT_TRUE(s.split) << s.reason;
  EXPECT_TRUE(checkMeshInvariants(mesh, ref).empty());
  int fractureFaces = 0;
  for (const BoundaryFace& b : boundaryFaces(mesh)) fractureFaces += b.fracture;
  EXPECT_GT(fractureFaces, 0);
  EXPECT_EQ(fractureFaces % 2, 0);  // each crack face has a partner across the crack
  EXPECT_EQ(fragments(mesh).size(), 1u);  // an interior crack does not separate the block
}

TEST(Remesh, ManyRandomCutsKeepEveryInvariantAndNoSlivers) {
  const Material m = remeshMaterial();
  TetMesh mesh = jitteredBlock(3, 9, m);  // 162 elements of 0.05 m cubes
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += 0.003 * Vec3(u(rng), u(rng), u(rng));
  MeshReference ref = referenceOf(mesh, m.density);
  ref.volumeFloor = 0;
  const double area0 = originalSurfaceArea(mesh);
  RemeshSettings settings;  // paper's 5 mm and 0.1 rad, 10% volume guard
  int splits = 0, snapped = 0;
  for (int cut = 0; cut < 150; ++cut) {
    const int32_t node = std::uniform_int_distribution<int32_t>(0, int32_t(mesh.nodeCount()) - 1)(rng);
    const Vec3 normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    const std::vector<double> volumesBefore = mesh.volume;
    const NodeSplit s = splitNode(mesh, m, node, normal, settings);
    snapped += s.snappedVertices;
    if (!s.split) continue;
    ++splits;
    for (std::size_t i = 0; i < s.touchedElements.size(); ++i) {
      const double fraction = mesh.volume[s.touchedElements[i]] / volumesBefore[s.parentElements[i]];
      // The guard promises minVolumeFraction; 1e-9 allows for rounding of the products.
      EXPECT_GE(fraction, settings.minVolumeFraction * (1 - 1e-9)) << "cut " << cut;
    }
    const std::vector<std::string> bad = checkMeshInvariants(mesh, ref);
    ASSERT_TRUE(bad.empty()) << "cut " << cut << ": " << bad.front();
    // Children of an original face tile it exactly, so the original surface area stays
    // put; 1e-12 relative is rounding of a few hundred triangle areas.
    ASSERT_NEAR(originalSurfaceArea(mesh), area0, 1e-12 * area0) << "cut " << cut;
  }
  // Not vacuous: most random cuts split something, and the guard or thresholds snapped.
  EXPECT_GE(splits, 60);
  EXPECT_GT(snapped, 0);
}

TEST(Remesh, PlaneMissingTheNodesElementsLeavesTheMeshUnchanged) {
  const Material m = remeshMaterial();
  GridSpec g;  // one cube: the corner node (0,0,0) with plane x = 0 has everything on one side
  TetMesh mesh = testing::buildGridMesh(g, m);
  const TetMesh before = mesh;
  const NodeSplit s = splitNode(mesh, m, 0, Vec3::UnitX());
  EXPECT_FALSE(s.split);
  EXPECT_FALSE(s.reason.empty());
  EXPECT_EQ(mesh.elements, before.elements);
  EXPECT_EQ(mesh.nodeCount(), before.nodeCount());
}

}  // namespace
}  // namespace fracture::sim
