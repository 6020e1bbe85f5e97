// What a split updates incrementally instead of rebuilding (the performance issue): the
// force kernel's blocks from the mesh's change log, and the element frequency bounds,
// cheap ones settled so the largest is exact. Each must give the same numbers as the
// full recomputation it replaces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <thread>

#include "sim/element_blocks.hpp"
#include "sim/remesh.hpp"
#include "sim/time_step.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

Material splitMaterial() { return testing::testMaterial(1e7, 0.25, 1000, 1.0); }

TetMesh jitteredBlock(int n, unsigned seed, const Material& m) {
  testing::GridSpec g;
  g.nx = g.ny = g.nz = n;
  g.jitter = 0.2;
  g.seed = seed;
  g.rotation = testing::arbitraryRotation();
  return testing::buildGridMesh(g, m);
}

bool sameBlocks(const ElementBlocks& a, const ElementBlocks& b) {
  return a.elements == b.elements && a.blocks == b.blocks && a.node == b.node && a.volume == b.volume &&
         a.grad.size() == b.grad.size() &&
         std::memcmp(a.grad.data(), b.grad.data(), a.grad.size() * sizeof(double)) == 0;
}

TEST(SplitCaches, IncrementalBlocksEqualARebuildAfterEverySplit) {
  const Material m = splitMaterial();
  TetMesh mesh = jitteredBlock(3, 5, m);
  ElementBlocks kept;
  kept.build(mesh);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int splits = 0, incremental = 0;
  for (int cut = 0; cut < 80; ++cut) {
    const int32_t node = std::uniform_int_distribution<int32_t>(0, int32_t(mesh.nodeCount()) - 1)(rng);
    const std::uint64_t before = kept.version;
    if (!splitNode(mesh, m, node, Vec3(u(rng), u(rng), u(rng)).normalized()).split) continue;
    ++splits;
    incremental += mesh.changeLogCovers(before);
    kept.refresh(mesh);
    ElementBlocks fresh;
    fresh.build(mesh);
    ASSERT_TRUE(sameBlocks(kept, fresh)) << "cut " << cut;
    EXPECT_TRUE(kept.current(mesh));
  }
  EXPECT_GE(splits, 30);
  // Most refreshes were updates, not rebuilds: the log resets only when it outgrows the
  // element count (+64), which on this 162-element block happens every ~20 splits.
  EXPECT_GE(incremental, splits * 3 / 4);
}

TEST(SplitCaches, BlocksRebuildWhenTheLogCannotVouchForThem) {
  const Material m = splitMaterial();
  TetMesh mesh = jitteredBlock(2, 3, m);
  ElementBlocks kept;
  kept.build(mesh);
  // Edited directly and re-indexed (as a test or a loader may do): the log is reset.
  std::swap(mesh.elements[0][0], mesh.elements[0][1]);
  mesh.updateElement(0, m);
  mesh.buildIncidence();
  EXPECT_FALSE(mesh.changeLogCovers(kept.version));
  // A version set from outside (a loaded checkpoint) breaks the log's continuity too.
  TetMesh loaded = mesh;
  loaded.version += 5;
  EXPECT_FALSE(loaded.changeLogCovers(mesh.version));
  kept.refresh(mesh);
  ElementBlocks fresh;
  fresh.build(mesh);
  EXPECT_TRUE(sameBlocks(kept, fresh));
}

// The cheap bound is above the exact one (a proven bound; its 1e-9 covers the eigen
// solver's rounding), exact for an isotropic element, and loose by a modest factor on
// jittered elements (so it clears most new elements without their eigen-solve).
TEST(SplitCaches, CheapFrequencyBoundIsAnUpperBoundAndNearlyTight) {
  for (double poisson : {0.0, 0.25, 0.45}) {
    const Material m = testing::testMaterial(1e7, poisson, 1000, 1.0);
    TetMesh mesh = jitteredBlock(3, 11, m);
    double worst = 1;
    for (std::size_t e = 0; e < mesh.elementCount(); ++e) {
      const double exact = elementOmegaSqBound(mesh.beta[e], mesh.volume[e], m);
      const double cheap = elementOmegaSqCheapBound(mesh.beta[e], mesh.volume[e], m);
      EXPECT_GE(cheap, exact) << "element " << e;
      worst = std::max(worst, cheap / exact);
    }
    std::printf("poisson %.2f: cheap / exact frequency bound up to %.3f\n", poisson, worst);
    EXPECT_LT(worst, 2.0);
    // A regular tetrahedron: beta^T beta is a multiple of the identity.
    const std::array<Vec3, 4> regular = {Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)};
    const ShapeGradients g = shapeGradients(regular);
    const double vol = std::abs(signedVolume(regular[0], regular[1], regular[2], regular[3]));
    EXPECT_NEAR(elementOmegaSqCheapBound(g, vol, m) / elementOmegaSqBound(g, vol, m), 1.0, 1e-8);
  }
}

TEST(SplitCaches, LargestFrequencyBoundAfterSplitsIsTheExactLargest) {
  const Material m = splitMaterial();
  TetMesh mesh = jitteredBlock(3, 13, m);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int splits = 0;
  for (int cut = 0; cut < 60; ++cut) {
    const int32_t node = std::uniform_int_distribution<int32_t>(0, int32_t(mesh.nodeCount()) - 1)(rng);
    splits += splitNode(mesh, m, node, Vec3(u(rng), u(rng), u(rng)).normalized()).split;
    double exactMax = 0;
    for (std::size_t e = 0; e < mesh.elementCount(); ++e) {
      const double exact = elementOmegaSqBound(mesh.beta[e], mesh.volume[e], m);
      ASSERT_GE(mesh.omegaSqBound[e], exact) << "cut " << cut << " element " << e;  // still a bound
      exactMax = std::max(exactMax, exact);
    }
    // The same bits as if every bound were exact: the step does not change.
    ASSERT_EQ(*std::max_element(mesh.omegaSqBound.begin(), mesh.omegaSqBound.end()), exactMax) << "cut " << cut;
  }
  EXPECT_GE(splits, 20);
}

// systemStableStep remembers recent answers (per thread); interleaved calls must still
// return what a fresh search, in a thread with nothing remembered, finds.
TEST(SplitCaches, RememberedStableStepsAreTheSearchedOnes) {
  auto fresh = [](Integrator i, double w, double d) {
    double h = 0;
    std::thread([&] { h = systemStableStep(i, w, d); }).join();
    return h;
  };
  const double a = fresh(Integrator::SymplecticEuler, 1e5, 1e-6);
  const double b = fresh(Integrator::ForwardEuler, 1e5, 1e-6);
  const double c = fresh(Integrator::SymplecticEuler, 2e5, 0.0);
  for (int i = 0; i < 6; ++i) {  // more distinct arguments than the cache holds
    EXPECT_EQ(systemStableStep(Integrator::SymplecticEuler, 1e5, 1e-6), a);
    EXPECT_EQ(systemStableStep(Integrator::ForwardEuler, 1e5, 1e-6), b);
    EXPECT_EQ(systemStableStep(Integrator::Taylor2, 3e5 + i, 1e-7), fresh(Integrator::Taylor2, 3e5 + i, 1e-7));
    EXPECT_EQ(systemStableStep(Integrator::SymplecticEuler, 2e5, 0.0), c);
  }
  EXPECT_NE(a, c);
}

}  // namespace
}  // namespace fracture::sim
