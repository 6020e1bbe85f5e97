// The closest point of a triangle: nearer than any point of a dense sampling of the
// triangle, and its weights give it back.
#include <gtest/gtest.h>

#include <random>

#include "sim/triangle_closest_point.hpp"

namespace fracture::sim {
namespace {

TEST(TriangleClosestPoint, IsNearestOfTheTriangleAndItsWeightsGiveItBack) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto random = [&] { return Vec3(u(rng), u(rng), u(rng)); };
  int regions[3] = {0, 0, 0};  // vertex, edge, face: every Voronoi region is reached
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 a = random(), b = random(), c = random(), p = 2 * random();
    if ((b - a).cross(c - a).norm() < 1e-2) continue;  // not degenerate
    const TriangleClosestPoint q = closestPointOnTriangle(p, a, b, c);
    const Vec3& w = q.weights;
    ASSERT_GE(w.minCoeff(), 0.0);
    ASSERT_NEAR(w.sum(), 1.0, 1e-15);
    EXPECT_LT((w[0] * a + w[1] * b + w[2] * c - q.point).norm(), 1e-14);  // rounding of |x| <= 1
    ++regions[(w.array() > 0).count() - 1];
    // No sample of the triangle (a 60 x 60 grid of weights) is nearer than the point.
    // Rounding of squared distances of order 1: 1e-12.
    double nearest = (q.point - p).squaredNorm();
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; i + j <= 60; ++j) {
        const Vec3 s = a + (i / 60.0) * (b - a) + (j / 60.0) * (c - a);
        EXPECT_GE((s - p).squaredNorm(), nearest - 1e-12) << "trial " << trial;
      }
  }
  EXPECT_GT(regions[0], 50);
  EXPECT_GT(regions[1], 50);
  EXPECT_GT(regions[2], 50);
}

}  // namespace
}  // namespace fracture::sim
