// The toughness field (sim/toughness_field.hpp): the random factor's mean, spread and
// correlation, the same bits for the same seed, weak planes, and the per-node
// thresholds it scales (sim/fracture_threshold.hpp).
#include "sim/toughness_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "sim/fracture_threshold.hpp"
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
// (measured 1.0003, 0.2001, 1.0020, 0.612).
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

}  // namespace
}  // namespace fracture::sim
