// The fracture stage in a running World: bars and a notched plate pulled or pushed at
// their ends (docs/method.md sec. 5), on irregular meshes in arbitrary orientations.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "sim/fracture.hpp"
#include "sim/fragments.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/toughness_field.hpp"
#include "sim/world.hpp"
#include "support/flying_apart_bar.hpp"
#include "support/pulled_bar.hpp"
#include "support/uniform_stretch_separation.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;
using test::barMaterial;
using test::FlyingApartBar;
using test::irregularBar;
using test::PulledBar;
using test::uniformStretchSeparation;

constexpr double kPi = 3.14159265358979323846;

double angleToAxisDegrees(const Vec3& normal, const Vec3& axis) {
  return std::acos(std::min(1.0, std::abs(normal.normalized().dot(axis)))) * 180 / kPi;
}

TEST(FractureStage, BarPulledApartCracksAcrossItsAxis) {
  const GridSpec g = irregularBar();
  // Toughness: what a uniform 1% stretch would produce, so the bar breaks at about 1%.
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  // 15/s: the middle would reach about 3.5% strain before the end waves meet there.
  FlyingApartBar bar(g, barMaterial(tau), 15.0, FractureSettings{});
  while (bar.world.time < 0.004) bar.world.step();  // ~770 steps; cracks start near 0.75 ms
  const FractureFrame frame = bar.stage->takeFrame();
  ASSERT_GE(frame.events.size(), 10u) << "too few fractures by t = " << bar.world.time;
  const TetMesh& mesh = bar.world.bodies[0].mesh;
  // Cracks start where the load is largest: away from the free ends (middle 3/5).
  const double s0 = bar.alongAxis(mesh.material[frame.events.front().node]);
  EXPECT_GT(s0, 0.2 * bar.length);
  EXPECT_LT(s0, 0.8 * bar.length);
  // The first burst of cracks opens across the axis: 10 degrees allows for the irregular
  // mesh (later cracks, in the unloading debris, may turn).
  for (std::size_t k = 0; k < 10; ++k)
    EXPECT_LE(angleToAxisDegrees(frame.events[k].normal, bar.axis), 10.0) << "event " << k;
  // The first crack really opens: its two node copies move apart (5 mm observed; 1 mm
  // is far above anything a bonded node pair could show, which is exactly 0).
  const FractureEvent& first = frame.events.front();
  EXPECT_GT((mesh.world[first.node] - mesh.world[first.nodeMinus]).norm(), 1e-3);
  const std::vector<std::string> bad = checkMeshInvariants(mesh, bar.reference);
  EXPECT_TRUE(bad.empty()) << bad.front();
}

// A toughness field directs where the bar breaks (sim/toughness_field.hpp). A band at
// 0.3 L at half the toughness fails first, although the middle is loaded longer: the
// band reaches its threshold at half the strain, 0.33 ms at 15/s, long before the free
// end's unloading wave gets there (0.3 L / c = 1.4 ms) and before the middle's first
// crack without it (~0.75 ms). Without a band, a 20% random field decides the place, and
// another seed another place.
TEST(FractureStage, ToughnessFieldDecidesWhereTheBarBreaks) {
  const GridSpec g = irregularBar();
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  const Vec3 axis = g.rotation * Vec3::UnitX();
  const double length = g.nx * g.h;
  const auto firstCrackAt = [&](const ToughnessFieldSettings& settings) {
    Material m = barMaterial(tau);
    m.toughnessField = std::make_shared<const ToughnessField>(settings);
    FlyingApartBar bar(g, m, 15.0, FractureSettings{});
    while (bar.world.time < 0.002 && bar.stage->total().nodesSplit == 0) bar.world.step();
    const FractureFrame frame = bar.stage->takeFrame();
    EXPECT_FALSE(frame.events.empty());
    return frame.events.empty() ? -1.0 : bar.alongAxis(bar.world.bodies[0].mesh.material[frame.events.front().node]);
  };
  ToughnessFieldSettings band;
  band.weakPlanes.push_back({g.offset + 0.3 * length * axis, axis, 1.5 * g.h, 0.5});
  const double s = firstCrackAt(band);
  EXPECT_NEAR(s, 0.3 * length, 0.75 * g.h + 0.2 * g.h);  // inside the band (nodes jittered 0.2 h)
  ToughnessFieldSettings random;
  random.spread = 0.2;
  random.correlationLength = 2 * g.h;
  random.seed = 1;
  const double a = firstCrackAt(random);
  random.seed = 2;
  const double b = firstCrackAt(random);
  std::printf("first crack: band at %.3f L, seeds 1 and 2 at %.3f L and %.3f L\n", s / length, a / length, b / length);
  EXPECT_GT(std::abs(a - b), 0.5 * g.h);
}

// One cell across, the crack has few nodes to cut through, so the same loading
// separates the bar within a few dozen steps.
TEST(FractureStage, ThinBarPulledApartSeparatesIntoTwoPieces) {
  GridSpec g = irregularBar();
  g.ny = g.nz = 1;
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  FlyingApartBar bar(g, barMaterial(tau), 15.0, FractureSettings{});
  std::vector<Fragment> pieces = fragments(bar.world.bodies[0].mesh);
  while (bar.world.time < 0.005 && pieces.size() < 2) {
    bar.world.step();
    pieces = fragments(bar.world.bodies[0].mesh);
  }
  ASSERT_GE(pieces.size(), 2u) << "still one piece at t = " << bar.world.time;
  // Stretched uniformly, the bar breaks at many cell boundaries at once, as a brittle
  // bar does (10 pieces at 0.87 ms observed: the two ends of 24% and 26%, six of one
  // cell, 7 to 9%, and two chips of 1.1% and 0.5%). Breaks, not crumbling: at least 90%
  // of the volume is in pieces of at least half a cell (1/24 of the bar).
  double volume = 0, inBreaks = 0;
  for (const Fragment& f : pieces) {
    volume += f.volume;
    if (f.volume >= bar.reference.totalVolume / (2.0 * g.nx)) inBreaks += f.volume;
  }
  EXPECT_GE(inBreaks, 0.9 * bar.reference.totalVolume);
  EXPECT_NEAR(volume, bar.reference.totalVolume, 1e-12 * bar.reference.totalVolume);  // rounding
  for (const FractureEvent& e : bar.stage->takeFrame().events)
    EXPECT_LE(angleToAxisDegrees(e.normal, bar.axis), 10.0) << "node " << e.node;  // as above
  const std::vector<std::string> bad = checkMeshInvariants(bar.world.bodies[0].mesh, bar.reference);
  EXPECT_TRUE(bad.empty()) << bad.front();
}

// A plate pulled slowly between clamps, with a slot cut into one edge off the middle:
// the slot's root concentrates the stress, so the first crack starts there.
TEST(FractureStage, NotchedPlateCracksAtTheNotch) {
  GridSpec g;
  g.nx = 12, g.ny = 1, g.nz = 6;
  g.h = 0.04;  // 0.48 m x 0.04 m x 0.24 m
  g.jitter = 0.15;
  g.seed = 23;
  g.rotation = testing::arbitraryRotation();
  g.offset = Vec3(-0.3, 0.1, 0.2);
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);  // unnotched plate breaks at 1%
  g.keepCube = [](int i, int, int k) { return !(i == 3 && k >= 3); };  // slot x in [0.12, 0.16], z >= 0.12
  PulledBar plate(g, barMaterial(tau), 0.2);
  while (plate.stage->total().nodesSplit == 0 && plate.strain() < 0.01) plate.step();
  const FractureFrame frame = plate.stage->takeFrame();
  ASSERT_FALSE(frame.events.empty()) << "no fracture by strain " << plate.strain();
  // Distance, in the plate's own frame, from the first failing node to the slot's root
  // edge (the segment x in [0.12, 0.16] at z = 0.12).
  const TetMesh& mesh = plate.world.bodies[0].mesh;
  const Vec3 q = g.rotation.transpose() * (mesh.material[frame.events.front().node] - g.offset);
  const double dx = std::max({0.12 - q.x(), 0.0, q.x() - 0.16});
  const double distance = std::hypot(dx, q.z() - 0.12);
  // Within one cell (plus jitter) of the root; the clamps are three cells away or more.
  EXPECT_LE(distance, 1.2 * g.h) << "first crack at " << q.transpose() << " (plate frame)";
  // And well before the unnotched plate's breaking strain: the notch concentrates stress.
  EXPECT_LT(plate.strain(), 0.8 * 0.01);
}

TEST(FractureStage, BarUnderCompressionDoesNotBreak) {
  const GridSpec g = irregularBar();
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  PulledBar bar(g, barMaterial(tau), -0.2);
  while (bar.world.time < 0.05) bar.step();  // 2% compression: twice the breaking stretch
  const FractureStatistics& s = bar.stage->total();
  EXPECT_EQ(s.nodesSplit, 0);
  EXPECT_EQ(s.nodesFailed, 0);
  EXPECT_GT(s.elementsScreened, 0);  // the check did run (the body is breakable)
  // Exact tensors at the end, unscreened. Observed 0.09: compression adds nothing to the
  // tensile side of zeta; the little there is comes from lateral Poisson stresses.
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(bar.world.bodies[0].mesh, bar.world.bodies[0].material, scratch, zeta);
  double peak = 0;
  for (const Mat3& z : zeta) peak = std::max(peak, largestEigenpair(z).value);
  EXPECT_LT(peak / tau, 0.5);
}

TEST(FractureStage, UnbreakableBodyPaysNothing) {
  GridSpec g = irregularBar();
  Material m = barMaterial(std::numeric_limits<double>::infinity());
  ASSERT_FALSE(m.breakable());
  FlyingApartBar bar(g, m, 15.0, FractureSettings{});
  for (int k = 0; k < 20; ++k) bar.world.step();
  EXPECT_EQ(bar.stage->total().steps, 20);
  EXPECT_EQ(bar.stage->total().elementsScreened, 0);  // not even the cheap bound ran
  EXPECT_EQ(bar.stage->total().elementsChecked, 0);   // no decomposition ran at all
  EXPECT_TRUE(bar.stage->separationTensors(0).empty());
}

// The whole stage (check, ordering, splits) gives the same mesh bit for bit on 1 and 2
// threads: per-element work is independent and every gather runs in incidence order.
TEST(FractureStage, SplitsAreBitIdenticalForOneAndTwoThreads) {
  const GridSpec g = irregularBar();
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    FlyingApartBar bar(g, barMaterial(tau), 15.0, FractureSettings{});
    while (bar.world.time < 0.001) bar.world.step();  // through the first burst of cracks
    EXPECT_GT(bar.stage->total().nodesSplit, 5);       // so there is something to compare
    return bar.world.bodies[0].mesh;
  };
  const TetMesh one = run(1), two = run(2);
  ASSERT_EQ(one.elements, two.elements);
  ASSERT_EQ(one.nodeCount(), two.nodeCount());
  EXPECT_EQ(0, std::memcmp(one.world.data(), two.world.data(), one.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(one.velocity.data(), two.velocity.data(), one.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(one.mass, two.mass);
}

}  // namespace
}  // namespace fracture::sim
