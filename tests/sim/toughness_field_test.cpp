// The toughness field (sim/toughness_field.hpp): the random factor's mean, spread and
// correlation, the same bits for the same seed, weak planes and polylines, factor boxes,
// a surface's vertex factors, and the per-node thresholds it scales
// (sim/fracture_threshold.hpp).
#include "sim/toughness_field.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "sim/fracture.hpp"
#include "sim/fracture_threshold.hpp"
#include "sim/fragments.hpp"
#include "sim/state_archive.hpp"
#include "support/flying_apart_bar.hpp"
#include "support/pulled_bar.hpp"
#include "support/uniform_stretch_separation.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

ToughnessFieldSettings randomField(double spread, double length, std::uint64_t seed) {
  ToughnessFieldSettings s;
  s.spread = spread;
  s.correlationLength = length;
  s.seed = seed;
  return s;
}

// Spatial statistics of one field over a cube 100 correlation lengths wide, 20,000
// points: the modes' own sums set them. Var g = (2/M) sum_i 1/2 = 1 as the box grows,
// and the lag correlation (1/M) sum_i cos(k_i . r) is a mean of M = 256 draws of
// cos(k . r), whose standard deviation is at most sqrt(1/(2M)) = 0.044, so 0.15
// (3.4 sigma) for it. The factor's mean and spread: the sampling error of a mean of
// 20,000 points of spread 0.2 is 0.0014, so 0.01 for both (about 7 of it); Var g within
// 0.05 likewise. The field and the points are seeded: the numbers are deterministic
// (measured 1.0009, 0.2010, 1.0118, 0.615; main before the boxes gave the same).
TEST(ToughnessField, RandomFactorHasItsMeanSpreadAndCorrelation) {
  const double l = 0.01;
  const ToughnessField field(randomField(0.2, l, 7));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 100 * l);
  double sum = 0, sum2 = 0, g2 = 0, lag = 0;
  const int n = 20000;
  const Vec3 r = l * Vec3(0.6, 0.0, 0.8);  // |r| = l: correlation exp(-1/2)
  for (int i = 0; i < n; ++i) {
    const Vec3 x(u(rng), u(rng), u(rng));
    const double f = field.factor(x);
    sum += f;
    sum2 += f * f;
    const double g = field.gaussian(x);
    g2 += g * g;
    lag += g * field.gaussian(x + r);
  }
  const double mean = sum / n, spread = std::sqrt(sum2 / n - mean * mean) / mean;
  std::printf("field: mean %.4f, spread %.4f, Var g %.4f, correlation at l %.4f (exp(-1/2) = %.4f)\n", mean, spread,
              g2 / n, lag / g2, std::exp(-0.5));
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(spread, 0.2, 0.01);
  EXPECT_NEAR(g2 / n, 1.0, 0.05);
  EXPECT_NEAR(lag / g2, std::exp(-0.5), 0.15);
}

TEST(ToughnessField, SameSeedSameBitsAnotherSeedAnotherField) {
  const ToughnessField a(randomField(0.2, 0.01, 11)), b(randomField(0.2, 0.01, 11)), c(randomField(0.2, 0.01, 12));
  double differs = 0;
  for (int i = 0; i < 100; ++i) {
    const Vec3 x = 0.001 * Vec3(i, 2 * i, -i);
    EXPECT_EQ(a.factor(x), b.factor(x));
    differs = std::max(differs, std::abs(a.factor(x) - c.factor(x)));
  }
  EXPECT_GT(differs, 0.05);  // 20% spread: two seeds differ by that much somewhere
}

TEST(ToughnessField, WeakPlaneScalesOnlyItsBand) {
  ToughnessFieldSettings s;
  s.weakPlanes.push_back({Vec3(0, 0, 0.1), Vec3::UnitZ(), 0.02, 0.5});
  const ToughnessField field(s);
  EXPECT_EQ(field.factor(Vec3(0.3, -0.2, 0.1)), 0.5);
  EXPECT_EQ(field.factor(Vec3(0.3, -0.2, 0.109)), 0.5);
  EXPECT_EQ(field.factor(Vec3(0.3, -0.2, 0.111)), 1.0);
  EXPECT_EQ(field.factor(Vec3(0, 0, 0)), 1.0);
}

// An L in the plane z = 0: (0, 0, 0) to (1, 0, 0) to (1, 1, 0), a band 0.2 wide (half
// width 0.1) at half the toughness. Each point is placed at a distance known by hand,
// 0.01 or more from the band's edge (far above rounding). The band is the set of points
// within 0.1 of a segment: round caps past the ends and round at the outer side of the
// corner, where a square (mitred) cap would also take in points up to 0.1 along both
// axes; near both segments (the inner corner) the factor applies once.
TEST(ToughnessField, PolylineScalesPointsWithinHalfItsWidthOfItsNearestSegment) {
  ToughnessFieldSettings s;
  s.weakPolylines.push_back({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)}, 0.2, 0.5});
  const ToughnessField field(s);
  const auto check = [&](const Vec3& x, double distance, double factor) {
    EXPECT_NEAR(ToughnessField::polylineDistance(s.weakPolylines[0], x), distance, 1e-12) << x.transpose();
    EXPECT_EQ(field.factor(x), factor) << x.transpose() << " at distance " << distance;
  };
  check(Vec3(0.5, 0.09, 0), 0.09, 0.5);          // beside the first leg
  check(Vec3(0.5, 0.11, 0), 0.11, 1.0);          //   just outside
  check(Vec3(0.5, -0.06, 0.07), std::hypot(0.06, 0.07), 0.5);   // off the L's plane: 3-D distance 0.0922
  check(Vec3(0.5, -0.07, 0.08), std::hypot(0.07, 0.08), 1.0);   //   0.1063: outside
  check(Vec3(1.09, 0.5, 0), 0.09, 0.5);          // beside the second leg
  check(Vec3(1.11, 0.5, 0), 0.11, 1.0);
  check(Vec3(0.95, 0.05, 0), 0.05, 0.5);         // inner corner, 0.05 from both legs: once, not 0.25
  check(Vec3(1.06, -0.07, 0), std::hypot(0.06, 0.07), 0.5);     // outer corner: 0.0922 from the corner point
  check(Vec3(1.08, -0.08, 0), std::hypot(0.08, 0.08), 1.0);     //   0.1131: outside (a mitre would take it)
  check(Vec3(-0.09, 0, 0), 0.09, 0.5);           // past the first end, on the line
  check(Vec3(-0.06, 0.07, 0), std::hypot(0.06, 0.07), 0.5);     //   round cap: 0.0922 from the end
  check(Vec3(-0.08, 0.07, 0), std::hypot(0.08, 0.07), 1.0);     //   0.1063: outside (a square cap would take it)
  check(Vec3(1, 1.09, 0), 0.09, 0.5);            // past the last end
  check(Vec3(1, 1.11, 0), 0.11, 1.0);
  check(Vec3(0.5, 0.5, 0), 0.5, 1.0);            // inside the L's angle, far from both legs
}

// A polyline's band multiplies with a plane's where they cross, as two planes do.
TEST(ToughnessField, PolylineAndPlaneMultiplyWhereTheyCross) {
  ToughnessFieldSettings s;
  s.weakPlanes.push_back({Vec3(0.5, 0, 0), Vec3::UnitX(), 0.02, 0.5});
  s.weakPolylines.push_back({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)}, 0.2, 0.4});
  const ToughnessField field(s);
  EXPECT_EQ(field.factor(Vec3(0.5, 0.05, 0)), 0.5 * 0.4);  // in both
  EXPECT_EQ(field.factor(Vec3(0.5, 0.5, 0)), 0.5);        // in the plane's band only
  EXPECT_EQ(field.factor(Vec3(0.2, 0.05, 0)), 0.4);       // in the polyline's only
}

// tau_n is the material's threshold times the factor at the node's rest position, for
// the paper's tau and for a strength, and the cached thresholds see the field.
TEST(ToughnessField, ScalesEveryNodesThreshold) {
  testing::GridSpec g;
  g.nx = 4, g.ny = 3, g.nz = 2;
  g.jitter = 0.2;
  g.seed = 3;
  auto field = std::make_shared<const ToughnessField>(randomField(0.3, 0.05, 5));
  for (const bool strength : {false, true}) {
    Material plain = testing::testMaterial(1e7, 0.25, 1000, strength ? INFINITY : 40.0);
    if (strength) plain.strength = 2e5;
    const TetMesh mesh = testing::buildGridMesh(g, plain);
    Material varied = plain;
    varied.toughnessField = field;
    EXPECT_FALSE(uniformThreshold(varied));
    NodeThresholds cache;
    cache.refresh(mesh, varied);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
      const auto node = static_cast<int32_t>(n);
      const double expected = nodeThreshold(mesh, plain, node) * field->factor(mesh.material[n]);
      EXPECT_EQ(nodeThreshold(mesh, varied, node), expected);
      EXPECT_EQ(cache[n], expected);
    }
  }
}

TEST(ToughnessField, FirstBoxListedWinsWhereBoxesOverlap) {
  ToughnessFieldSettings s;
  s.boxes.push_back({Vec3(0, 0, 0), Vec3(1, 1, 1), 0.5});
  s.boxes.push_back({Vec3(0.5, 0, 0), Vec3(2, 1, 1), 0.25});
  const ToughnessField field(s);
  EXPECT_EQ(field.factor(Vec3(0.2, 0.5, 0.5)), 0.5);   // in the first only
  EXPECT_EQ(field.factor(Vec3(0.7, 0.5, 0.5)), 0.5);   // in both: the first
  EXPECT_EQ(field.factor(Vec3(1.5, 0.5, 0.5)), 0.25);  // in the second only
  EXPECT_EQ(field.factor(Vec3(1.0, 1.0, 1.0)), 0.5);   // the boundary is inside
  EXPECT_EQ(field.factor(Vec3(2.5, 0.5, 0.5)), 1.0);   // in none
  EXPECT_EQ(field.factor(Vec3(0.5, -0.01, 0.5)), 1.0);
}

// A square in z = 0 (two triangles) whose vertex factors are linear in x: the factor
// interpolated at a point's foot on the square is that linear function there, exactly up
// to rounding (1e-12: barycentric weights of unit-size numbers carry errors near 1e-16).
SurfaceFactor linearSquare(double x0, double x1, double y0, double y1, double z, double a, double b) {
  SurfaceFactor s;
  s.vertices = {Vec3(x0, y0, z), Vec3(x1, y0, z), Vec3(x1, y1, z), Vec3(x0, y1, z)};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  for (const Vec3& v : s.vertices) s.factor.push_back(a + b * v.x());
  return s;
}

TEST(ToughnessField, SurfaceFactorIsInterpolatedAtTheClosestSurfacePoint) {
  ToughnessFieldSettings s;
  s.surface = linearSquare(0, 1, 0, 1, 0, 0.2, 0.6);
  const ToughnessField field(s);
  // Above and below the square: the foot is straight down, the factor 0.2 + 0.6 x.
  for (const Vec3& p : {Vec3(0.3, 0.4, 0.2), Vec3(0.9, 0.1, -0.5), Vec3(0.5, 0.5, 0.0), Vec3(0.25, 0.75, 3.0)})
    EXPECT_NEAR(field.factor(p), 0.2 + 0.6 * p.x(), 1e-12) << p.transpose();
  // Beyond an edge or a corner: the foot is on it.
  EXPECT_NEAR(field.factor(Vec3(1.7, 0.5, 0.3)), 0.8, 1e-12);   // past the edge x = 1
  EXPECT_NEAR(field.factor(Vec3(-2.0, -1.0, 0.1)), 0.2, 1e-12);  // past the corner (0, 0)
  EXPECT_NEAR(field.factor(Vec3(0.4, 1.3, 0.0)), 0.44, 1e-12);  // past the edge y = 1
}

// Distance from p to segment ab, and to triangle abc (inside its prism: to its plane;
// else to the nearest edge): written apart from the field's Voronoi-region search.
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}
double triangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const Vec3 q = p - n.dot(p - a) * n;
  const bool inside = (b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
                      (a - c).cross(q - c).dot(n) >= 0;
  if (inside) return std::abs(n.dot(p - a));
  return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}

// Many triangles: the tree search picks the triangle that trying every one picks (and
// takes its factor there, bit for bit: the same triangle, the same weights).
TEST(ToughnessField, SurfaceSearchTreeAgreesWithTryingEveryTriangle) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), f(0.1, 2);
  ToughnessFieldSettings s;
  for (int t = 0; t < 300; ++t) {  // a soup of small random triangles in a 2 m cube
    const Vec3 c(u(rng), u(rng), u(rng));
    for (int k = 0; k < 3; ++k) {
      s.surface.vertices.push_back(c + 0.1 * Vec3(u(rng), u(rng), u(rng)));
      s.surface.factor.push_back(f(rng));
    }
    s.surface.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
  }
  const ToughnessField tree(s);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p(1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng));
    double best = INFINITY;
    std::size_t nearest = 0;
    for (std::size_t t = 0; t < s.surface.triangles.size(); ++t) {
      const auto& tri = s.surface.triangles[t];
      const double d = triangleDistance(p, s.surface.vertices[tri[0]], s.surface.vertices[tri[1]], s.surface.vertices[tri[2]]);
      if (d < best) best = d, nearest = t;
    }
    ToughnessFieldSettings one = s;
    one.surface.triangles = {s.surface.triangles[nearest]};
    EXPECT_EQ(tree.factor(p), ToughnessField(one).factor(p)) << "point " << i;
  }
}

// The surface factor reaches the nodes: each node's threshold is its strength threshold
// times the factor at its foot on a square through the bar's mid-height.
TEST(ToughnessField, SurfaceFactorScalesTheThresholdOfEveryNode) {
  testing::GridSpec g;
  g.nx = 6, g.ny = 2, g.nz = 2;
  g.h = 0.05;
  g.jitter = 0.2;
  g.seed = 4;
  Material plain = testing::testMaterial(1e7, 0.25, 1000, INFINITY);
  plain.strength = 2e5;
  const TetMesh mesh = testing::buildGridMesh(g, plain);
  Material varied = plain;
  ToughnessFieldSettings s;
  // Covers x in [0, 0.15] of the 0.3 m bar: nodes beyond take the edge's factor 0.5.
  s.surface = linearSquare(0, 0.15, -0.1, 0.2, 0.05, 0.2, 2.0);
  varied.toughnessField = std::make_shared<const ToughnessField>(s);
  NodeThresholds cache;
  cache.refresh(mesh, varied);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    const double x = mesh.material[n].x();
    const double expected = nodeThreshold(mesh, plain, static_cast<int32_t>(n)) * (0.2 + 2.0 * std::min(x, 0.15));
    EXPECT_NEAR(cache[n], expected, 1e-12 * expected) << "node " << n << " at x " << x;
  }
}

// A bar flying apart with a box at 0.3 L where the toughness is halved breaks in the box,
// though its middle is loaded longest (the same reasons as FractureStage.
// ToughnessFieldDecidesWhereTheBarBreaks gives for a weak plane; the bar here is not
// rotated, so the axis-aligned box is a slab across it).
testing::GridSpec straightBar() {
  testing::GridSpec g;
  g.nx = 12, g.ny = 3, g.nz = 3;
  g.h = 0.04;
  g.jitter = 0.2;
  g.seed = 17;
  g.offset = Vec3(0.2, -0.1, 0.5);
  return g;
}

using test::barMaterial;

TEST(ToughnessField, BarUnderTensionBreaksInsideAWeakBox) {
  const testing::GridSpec g = straightBar();
  const double tau = test::uniformStretchSeparation(g, barMaterial(1), 0.01);
  const double length = g.nx * g.h, x0 = g.offset.x() + 0.3 * length;
  ToughnessFieldSettings s;
  s.boxes.push_back({Vec3(x0 - 0.75 * g.h, -1, -1), Vec3(x0 + 0.75 * g.h, 1, 1), 0.5});
  Material m = barMaterial(tau);
  m.toughnessField = std::make_shared<const ToughnessField>(s);
  test::FlyingApartBar bar(g, m, 15.0, FractureSettings{});
  while (bar.world.time < 0.002 && bar.stage->total().nodesSplit == 0) bar.world.step();
  const FractureFrame frame = bar.stage->takeFrame();
  ASSERT_FALSE(frame.events.empty()) << "no crack by t = " << bar.world.time;
  const double x = bar.world.bodies[0].mesh.material[frame.events.front().node].x();
  std::printf("first crack at %.3f L (box 0.3 L +- 0.075 L)\n", (x - g.offset.x()) / length);
  // Inside the box: the box's own half-width (its boundary is inside).
  EXPECT_GE(x, x0 - 0.75 * g.h);
  EXPECT_LE(x, x0 + 0.75 * g.h);
}

// A plate (x along the load, z across it, one cell thick in y) with a V-shaped score
// across it: a bent weak polyline.
testing::GridSpec plate() {
  testing::GridSpec g;
  g.nx = 16, g.ny = 1, g.nz = 12;
  g.h = 0.025;  // 0.4 x 0.025 x 0.3 m, 1,152 elements
  g.jitter = 0.2;
  g.seed = 9;
  return g;
}

WeakPolyline plateScore(const testing::GridSpec& g) {
  const double length = g.nx * g.h, height = g.nz * g.h, y = 0.5 * g.ny * g.h;
  // From beyond the bottom edge at 0.2 L to the apex at 0.4 L, mid-height, and back to
  // beyond the top edge: legs 24 degrees off the plane across the load.
  const double extend = 0.1 * height;
  return {{Vec3(0.2 * length, y, -extend), Vec3(0.4 * length, y, 0.5 * height), Vec3(0.2 * length, y, height + extend)},
          2 * g.h,
          0.3};
}

struct PlateRun {
  std::vector<Vec3> splits;   // material positions of the split nodes, in order
  double firstSplit = 0;      // s
  std::size_t pieces = 1;     // over a tenth of the volume
  double time = 0;            // s, when it came apart (or the run ended)
  int steps = 0;
  std::size_t misplaced = 0;  // elements off the band (by a margin) not in their side's piece
};

// Pieces over a tenth of the body's volume (not the crumbs a crack may chip off).
std::size_t largePieces(const TetMesh& mesh) {
  std::size_t n = 0;
  for (const Fragment& f : fragments(mesh)) n += f.volume > 0.1 * mesh.totalVolume();
  return n;
}

// Pulls the plate (both ends clamped, one driven at `speed`, m/s) until it is in two large
// pieces or `until` (s). Then each element whose rest centroid lies more than `margin`
// from the score is checked against the side of the score it lies on: all on the apex's
// side must be in one piece, all on the other side in another.
PlateRun pullPlateApart(const Material& m, const WeakPolyline& score, double margin, double speed, double until) {
  test::PulledBar bar(plate(), m, speed);
  PlateRun out;
  int steps = 0;
  while (bar.world.time < until && out.pieces < 2) {
    bar.step();
    for (const FractureEvent& e : bar.stage->takeFrame().events) {
      if (out.splits.empty()) out.firstSplit = bar.world.time;
      out.splits.push_back(bar.world.bodies[0].mesh.material[e.node]);
    }
    if (++steps % 10 == 0) out.pieces = largePieces(bar.world.bodies[0].mesh);
  }
  out.steps = steps;
  out.time = bar.world.time;
  const TetMesh& mesh = bar.world.bodies[0].mesh;
  std::vector<int32_t> piece;
  fragments(mesh, &piece);
  // The score's x at height z (its legs from (0.2 L, below) to (0.4 L, H / 2) and back).
  const Vec3 &low = score.points[0], &apex = score.points[1];
  const auto scoreX = [&](double z) {
    return low.x() + (apex.x() - low.x()) * (1 - std::abs(z - apex.z()) / (apex.z() - low.z()));
  };
  int32_t apexSide = -1, farSide = -1;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e) {
    Vec3 c = Vec3::Zero();
    for (const int32_t v : mesh.elements[e]) c += 0.25 * mesh.material[v];
    if (ToughnessField::polylineDistance(score, c) <= margin) continue;
    int32_t& side = c.x() > scoreX(c.z()) ? apexSide : farSide;
    if (side < 0) side = piece[e];
    out.misplaced += piece[e] != side;
  }
  out.misplaced += apexSide == farSide;  // both sides in one piece: not split along the score
  return out;
}

// A bent score decides where a plate breaks. The plate is pulled apart slowly: at
// 0.05 m/s the stress wave from the driven end, rho c v = 1000 x 110 x 0.05 = 5.5e3 Pa,
// is under a fifth of the score's strength (0.3 x 1e5 Pa), and a wave crosses the plate
// (0.4 m at 110 m/s, 3.6 ms) while the strain grows by 0.045%, about a seventh of the
// score's failure strain: the plate is stretched nearly statically, so each node fails where
// its own threshold is reached. The score's legs are 24 degrees off the plane across the
// load; the crack has to turn at the apex to follow it.
TEST(ToughnessField, PlateWithAVShapedScoreBreaksAlongIt) {
  const testing::GridSpec g = plate();
  const WeakPolyline score = plateScore(g);
  Material plain = barMaterial(INFINITY);
  plain.strength = 1e5;  // 1% of E
  Material scored = plain;
  ToughnessFieldSettings s;
  s.weakPolylines.push_back(score);
  scored.toughnessField = std::make_shared<const ToughnessField>(s);
  const auto inBand = [&](const std::vector<Vec3>& points) {
    double n = 0;
    for (const Vec3& u : points) n += ToughnessField::polylineDistance(score, u) <= 0.5 * score.width;
    return n / static_cast<double>(points.size());
  };
  const TetMesh mesh = testing::buildGridMesh(g, plain);
  const double nodeShare = inBand(mesh.material);
  // Margin: the band's half width and one element, since a split at a node on the band's
  // edge cuts that node's elements, which reach an element beyond it.
  const double margin = 0.5 * score.width + g.h;
  const PlateRun a = pullPlateApart(scored, score, margin, 0.05, 0.1);
  const PlateRun b = pullPlateApart(plain, score, margin, 0.05, 0.1);
  std::printf("band: %.3f of the nodes; scored: first split %.1f ms, %zu pieces at %.1f ms (%d steps), %.3f of %zu "
              "splits in the band, %zu elements misplaced; unscored: first split %.1f ms, %zu pieces at %.1f ms (%d "
              "steps), %.3f of %zu splits in the band, %zu misplaced\n",
              nodeShare, 1e3 * a.firstSplit, a.pieces, 1e3 * a.time, a.steps, inBand(a.splits), a.splits.size(),
              a.misplaced, 1e3 * b.firstSplit, b.pieces, 1e3 * b.time, b.steps, inBand(b.splits), b.splits.size(),
              b.misplaced);
  ASSERT_FALSE(a.splits.empty());
  ASSERT_FALSE(b.splits.empty());
  // Measured (2026-12-23): the band holds 0.104 of the nodes. Scored, the plate first
  // splits at 21.5 ms (0.27% strain, 0.34 of the unscored plate's), and at 25.3 ms it is
  // in two pieces along the V (445 and 936 elements), all 81 splits in the band.
  // Unscored, it first splits at 63.8 ms (0.80%) beside the driven clamp, then beside the
  // fixed one and at x = 0.1 to 0.15 m, and is in two pieces at 81.9 ms, 0.177 of its 215
  // splits in the band.
  EXPECT_EQ(a.pieces, 2u) << "the scored plate did not come apart by " << a.time << " s";
  // At least 0.9 of the splits in the band: a split at a node on the band's edge may
  // overload a neighbour just outside it where the crack turns (at the apex), but the
  // crack runs in the band, at 0.3 of the strength, not beside it.
  EXPECT_GE(inBand(a.splits), 0.9);
  // And the two pieces are the two sides of the V: no element off the band (by the
  // margin) is in the piece of the other side, and no crumb is chipped off there.
  EXPECT_EQ(a.misplaced, 0u);
  // Without the score the band's place draws no more splits than a crack that happens
  // to cross it collects: under 0.3, about three times its share of the nodes (measured
  // 0.177: the crack from the fixed clamp crosses the lower leg's place).
  EXPECT_LT(inBand(b.splits), 0.3);
  EXPECT_GT(b.misplaced, 0u);  // its pieces are not the V's sides
}

// Boxes, a polyline and a surface factor give the same bits on 1 and 2 threads, through
// cracking.
TEST(ToughnessField, BoxesPolylineAndSurfaceGiveTheSameBitsOnOneAndTwoThreads) {
  const testing::GridSpec g = straightBar();
  const double tau = test::uniformStretchSeparation(g, barMaterial(1), 0.01);
  const double length = g.nx * g.h, x0 = g.offset.x();
  ToughnessFieldSettings s;
  s.boxes.push_back({Vec3(x0 + 0.25 * length, -1, -1), Vec3(x0 + 0.35 * length, 1, 1), 0.6});
  s.surface = linearSquare(x0, x0 + length, -0.2, 0.1, 0.56, 0.7, 0.5);
  // A V across the bar at 0.6 to 0.7 L (the bar spans y in [-0.1, 0.02], z in [0.5, 0.62]).
  s.weakPolylines.push_back(
      {{Vec3(x0 + 0.6 * length, -0.2, 0.45), Vec3(x0 + 0.7 * length, -0.04, 0.56), Vec3(x0 + 0.6 * length, 0.12, 0.67)},
       1.5 * g.h,
       0.6});
  s.spread = 0.2;
  s.correlationLength = 2 * g.h;
  Material m = barMaterial(tau);
  m.toughnessField = std::make_shared<const ToughnessField>(s);
  const auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    test::FlyingApartBar bar(g, m, 15.0, FractureSettings{});
    while (bar.world.time < 0.0015) bar.world.step();
    EXPECT_GT(bar.stage->total().nodesSplit, 0);  // it cracked
    StateWriter out;
    bar.world.saveState(out);
    return fnv1a64(out.bytes());
  };
  EXPECT_EQ(run(1), run(2));
}

}  // namespace
}  // namespace fracture::sim
