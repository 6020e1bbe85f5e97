// Crack fronts (sim/crack_front.hpp, docs/crack_fronts.md): which nodes are on a front,
// a higher threshold for new cracks once a body has one, and regrowth within a step so
// a crack's speed does not depend on the step size.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "sim/crack_front.hpp"
#include "sim/fracture.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/remesh.hpp"
#include "sim/world.hpp"
#include "support/flying_apart_bar.hpp"
#include "support/uniform_stretch_separation.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

Material plateMaterial(double toughness) { return testing::testMaterial(1e7, 0.25, 1000, toughness, 0); }


// Rayleigh wave speed, the standard approximation c_R = c_s (0.862 + 1.14 nu) / (1 + nu).
double rayleighSpeed(const Material& m) {
  const double nu = m.poissonRatio();
  return std::sqrt(m.mu / m.density) * (0.862 + 1.14 * nu) / (1 + nu);
}

TEST(CrackFront, FrontIsTheStarOfTheFractureFaces) {
  GridSpec g;
  g.nx = g.ny = g.nz = 4;
  g.h = 0.05;
  g.jitter = 0.15;
  const Material m = plateMaterial(1);
  TetMesh mesh = testing::buildGridMesh(g, m);
  ASSERT_FALSE(hasCrack(mesh));  // a meshed solid: every boundary face is original
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) ASSERT_FALSE(onCrackFront(mesh, static_cast<int32_t>(n)));
  // The interior node nearest the centre, split across x.
  int32_t centre = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    if ((mesh.material[n] - Vec3::Constant(0.1)).norm() < (mesh.material[centre] - Vec3::Constant(0.1)).norm())
      centre = static_cast<int32_t>(n);
  const NodeSplit split = splitNode(mesh, m, centre, Vec3::UnitX());
  ASSERT_TRUE(split.split) << split.reason;
  EXPECT_TRUE(hasCrack(mesh));
  // Exactly the corners of elements with a fracture face are on the front: the split
  // node's two copies and their elements' other corners, no node two elements away.
  std::vector<uint8_t> expected(mesh.nodeCount(), 0);
  int fractureFaces = 0;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f)
      if (isFractureFace(mesh, static_cast<int32_t>(e), f)) {
        ++fractureFaces;
        for (int32_t v : mesh.elements[e]) expected[v] = 1;
      }
  EXPECT_GT(fractureFaces, 0);
  EXPECT_TRUE(onCrackFront(mesh, split.nodePlus));
  EXPECT_TRUE(onCrackFront(mesh, split.nodeMinus));
  int front = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    EXPECT_EQ(onCrackFront(mesh, static_cast<int32_t>(n)), expected[n] == 1) << "node " << n;
    front += expected[n];
    if (expected[n]) {
      EXPECT_LT((mesh.material[n] - mesh.material[centre]).norm(), 2.5 * g.h) << "node " << n;
    }
  }
  EXPECT_LT(front, static_cast<int>(mesh.nodeCount()) / 2);
  // Every fracture face lies in the plane x = x_centre (the split's plane, in material
  // coordinates, snapped vertices included).
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f)
      if (isFractureFace(mesh, static_cast<int32_t>(e), f)) {
        for (int c : kTetFaces[f])
          EXPECT_LT(std::abs(mesh.material[mesh.elements[e][c]].x() - mesh.material[centre].x()), 0.6 * g.h);
      }
}

// A thin plate (x: load, z: across, one cell thick in y) with a slot cut into its lower
// edge in the middle, prestretched uniformly along x between clamped ends and released
// at rest: the slot's root is the only place the stress exceeds the toughness, and the
// crack runs up across the plate. Only the slot's root can start a crack, so the
// crack's tip is the highest failing node.
struct NotchedPlate {
  static constexpr int kCells = 16;
  static constexpr double kH = 0.01;    // m; a 0.16 m square, 1 cm thick
  static constexpr int kSlotDepth = 3;  // cells
  static constexpr double kStretch = 0.01;
  GridSpec grid;
  World world;
  FractureStage* stage = nullptr;

  static GridSpec plateGrid() {
    GridSpec g;
    g.nx = g.nz = kCells;
    g.ny = 1;
    g.h = kH;
    g.jitter = 0.15;
    g.seed = 5;
    g.keepCube = [](int i, int, int k) { return !(i == kCells / 2 && k < kSlotDepth); };
    return g;
  }

  NotchedPlate(double toughness, double safety, const FractureSettings& settings) : grid(plateGrid()) {
    Body body;
    body.name = "plate";
    body.material = plateMaterial(toughness);
    body.mesh = testing::buildGridMesh(grid, body.material);
    const double length = kCells * kH;
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) {
      const double x = body.mesh.material[n].x();
      body.mesh.world[n].x() += kStretch * (x - length / 2);
      if (x < 1e-9 || x > length - 1e-9) body.mesh.fixed[n] = 1;
    }
    world.bodies.push_back(std::move(body));
    world.gravity = Vec3::Zero();
    world.safetyFactor = safety;
    auto s = std::make_unique<FractureStage>(settings);
    stage = s.get();
    world.postStepStages.push_back(std::move(s));
    world.initialize();
  }

  // The crack tip's height above the slot's root (m) at the end of each recorded time:
  // the highest material z of the nodes failed so far.
  struct Tip {
    std::vector<double> time, height;
    double at(double t) const {  // last height recorded at or before t (0 before the first)
      double h = 0;
      for (std::size_t k = 0; k < time.size() && time[k] <= t; ++k) h = height[k];
      return h;
    }
  };
  Tip run(double duration) {
    Tip tip;
    double highest = 0;
    while (world.time < duration) {
      world.step();
      const TetMesh& mesh = world.bodies[0].mesh;
      for (const FractureEvent& e : stage->takeFrame().events)
        highest = std::max(highest, mesh.material[e.node].z() - kSlotDepth * kH);
      tip.time.push_back(world.time);
      tip.height.push_back(highest);
    }
    return tip;
  }
};

// The separation a uniform stretch puts on the unslotted plate's nodes: the toughness
// scale. At 1.3x the prestretch's, only the slot's root, where the stress concentrates,
// can fail.
double plateToughness() {
  GridSpec g = NotchedPlate::plateGrid();
  g.keepCube = nullptr;
  const Material m = plateMaterial(1);
  TetMesh mesh = testing::buildGridMesh(g, m);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n].x() += 1.3 * NotchedPlate::kStretch * mesh.material[n].x();
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, m, scratch, zeta);
  double best = 0;
  for (const Mat3& z : zeta) best = std::max(best, largestEigenpair(z).value);
  return best;
}

// Median over the elements of their longest edge, m: what "one element" is here.
double elementLength(const TetMesh& mesh) {
  std::vector<double> longest;
  for (const Tet& t : mesh.elements) {
    double l = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) l = std::max(l, (mesh.material[t[i]] - mesh.material[t[j]]).norm());
    longest.push_back(l);
  }
  std::nth_element(longest.begin(), longest.begin() + longest.size() / 2, longest.end());
  return longest[longest.size() / 2];
}

// The crack runs across the prestretched plate at the same pace at two step sizes
// (safety 0.9 and 0.3 of the stable step: 2.2 to 3x apart), within one element (the
// tip's height is quantized by the nodes, about one cube apart), and below the Rayleigh
// speed. Measured (this test's output, docs/crack_fronts.md): steps 2.44e-5 and
// 8.14e-6 s, tip histories at most 0.60 element apart, 0.883 and 0.915 c_R, and the same
// with and without regrowth: in a crack the dynamics drive, no node a split touches is
// above tau_n at the same state, so no regrowth pass splits anything (the split counts
// match), and one element per step already allows h / dt > c_p > c_R at a stable step.
TEST(CrackSpeed, TipPositionDoesNotDependOnTheStepAndStaysBelowRayleigh) {
  const double tau = plateToughness();
  const double cR = rayleighSpeed(plateMaterial(tau));
  const double duration = 0.004;
  double element = 0;
  for (int passes : {0, 4}) {
    FractureSettings s;
    s.regrowthPasses = passes;
    NotchedPlate coarse(tau, 0.9, s), fine(tau, 0.3, s);
    element = elementLength(coarse.world.bodies[0].mesh);
    const double dtCoarse = coarse.world.timeStep(), dtFine = fine.world.timeStep();
    const NotchedPlate::Tip a = coarse.run(duration), b = fine.run(duration);
    double worst = 0;
    for (double t = 0; t <= duration; t += duration / 400) worst = std::max(worst, std::abs(a.at(t) - b.at(t)));
    // Speed: from the first split to the tip at 80% of the ligament (13 cells).
    const double ligament = (NotchedPlate::kCells - NotchedPlate::kSlotDepth) * NotchedPlate::kH;
    auto speed = [&](const NotchedPlate::Tip& tip) {
      double start = -1, end = -1, z0 = 0;
      for (std::size_t k = 0; k < tip.time.size(); ++k) {
        if (start < 0 && tip.height[k] > -1 && k > 0 && tip.height[k] != tip.height[k - 1]) start = tip.time[k], z0 = tip.height[k];
        if (end < 0 && tip.height[k] >= 0.8 * ligament) end = tip.time[k];
      }
      EXPECT_GT(start, 0);
      EXPECT_GT(end, start) << "the crack did not cross 80% of the plate by " << duration << " s";
      return (0.8 * ligament - z0) / (end - start);
    };
    const double va = speed(a), vb = speed(b);
    std::printf("regrowth_passes %d: steps %.3g / %.3g s, splits %lld / %lld, tip history differs by at most %.4f m "
                "(%.2f elements of %.4f m); speed %.1f / %.1f m/s = %.3f / %.3f c_R (c_R %.1f m/s)\n",
                passes, dtCoarse, dtFine, coarse.stage->total().nodesSplit, fine.stage->total().nodesSplit, worst,
                worst / element, element, va, vb, va / cR, vb / cR, cR);
    EXPECT_LT(worst, element);
    EXPECT_LT(va, cR);
    EXPECT_LT(vb, cR);
    EXPECT_GT(std::min(va, vb), 0.3 * cR);  // it does run dynamically, not creep
  }
}

// Regrowth does what it says where it can act: a block stretched past its strength
// everywhere (so the nodes a split touches are above their threshold at the same
// state), one fracture stage call: the first pass is the paper's, bit for bit, and the
// extra passes split only nodes the earlier splits touched, more of them for more passes.
TEST(CrackFront, RegrowthPassesRetestTheTouchedNodesInTheSameStep) {
  GridSpec g;
  g.nx = 6, g.ny = g.nz = 2;
  g.h = 0.02;
  g.jitter = 0.15;
  Material m = testing::testMaterial(1e7, 0.25, 1000);
  m.strength = 1e5;  // the stretch below gives about 2.4e5 Pa along x
  auto stepOnce = [&](int passes) {
    TetMesh mesh = testing::buildGridMesh(g, m);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n].x() += 0.02 * mesh.material[n].x();
    Body body;
    body.material = m;
    body.mesh = std::move(mesh);
    FractureSettings settings;
    settings.regrowthPasses = passes;
    FractureScratch scratch;
    FractureStatistics stats;
    std::vector<FractureEvent> events;
    fractureBody(body, 0, 0.0, settings, scratch, stats, events);
    return events;
  };
  const std::vector<FractureEvent> one = stepOnce(0), more = stepOnce(3);
  ASSERT_FALSE(one.empty());
  ASSERT_GT(more.size(), one.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(more[k].node, one[k].node);
    EXPECT_EQ(more[k].separation, one[k].separation);
  }
  std::printf("splits in one step: %zu with the paper's one pass, %zu with 3 regrowth passes\n", one.size(), more.size());
}

// Crack fronts and regrowth give the same bits for 1 and 2 threads (the passes are
// sequential; the per-node work they call is the stage's).
TEST(CrackFront, SameBitsForOneAndTwoThreads) {
  const double tau = plateToughness();
  auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    FractureSettings s;
    s.regrowthPasses = 4;
    s.initiationFactor = 1.5;
    NotchedPlate plate(tau, 0.9, s);
    plate.run(0.002);
    EXPECT_GT(plate.stage->total().nodesSplit, 5);
    return plate.world.bodies[0].mesh;
  };
  const TetMesh one = run(1), two = run(2);
  ASSERT_EQ(one.elements, two.elements);
  ASSERT_EQ(one.nodeCount(), two.nodeCount());
  EXPECT_EQ(0, std::memcmp(one.world.data(), two.world.data(), one.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(one.velocity.data(), two.velocity.data(), one.nodeCount() * sizeof(Vec3)));
}

// A thin bar (one cell across) whose halves fly apart (v = rate (x - L/2)) is stretched
// nearly uniformly, so under the paper's rule it cracks at more than one place. With an initiation factor,
// after the first split only the crack's front grows at tau_n: the cracks stay at one
// place along the bar.
TEST(CrackFront, InitiationFactorKeepsOneCrack) {
  GridSpec g;
  g.nx = 12, g.ny = g.nz = 1;
  g.h = 0.04;
  g.jitter = 0.2;
  g.seed = 17;
  // 8/s: the middle reaches the 1% stretch of the toughness at about 1.3 ms, and the
  // loading goes on past it (the unloading waves from the free ends meet later).
  constexpr double kRate = 8.0, kDuration = 0.004;
  auto crackPlaces = [&](double factor) {
    auto material = [](double toughness) { return testing::testMaterial(1e7, 0.25, 1000, toughness, 2e-5); };
    const double tau = test::uniformStretchSeparation(g, material(1), 0.01);  // a 1% stretch reaches it
    FractureSettings s;
    s.initiationFactor = factor;
    test::FlyingApartBar bar(g, material(tau), kRate, s);
    std::vector<double> where;
    while (bar.world.time < kDuration) {
      bar.world.step();
      for (const FractureEvent& e : bar.stage->takeFrame().events)
        where.push_back(bar.world.bodies[0].mesh.material[e.node].x());
    }
    // Crack places: the split positions along the bar, grouped where they lie within a cell.
    std::sort(where.begin(), where.end());
    int places = where.empty() ? 0 : 1;
    for (std::size_t k = 1; k < where.size(); ++k) places += where[k] - where[k - 1] > g.h;
    std::printf("initiation_factor %.2f: %zu splits at %d places\n", factor, where.size(), places);
    return places;
  };
  // Measured: 4 splits at 2 places under the paper's rule, 3 splits at 1 place with the
  // factor (at 15/s the load runs past 5 tau_n and every rule cracks it at 3 places).
  const int paper = crackPlaces(1.0), fronts = crackPlaces(2.0);
  EXPECT_GE(paper, 2);
  EXPECT_EQ(fronts, 1);
}

}  // namespace
}  // namespace fracture::sim
