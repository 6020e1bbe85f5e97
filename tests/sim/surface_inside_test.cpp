// The inside test of a closed triangle surface (sim/surface_inside.hpp) against shapes
// whose inside is known exactly: a cube with grid-split faces (|x|, |y|, |z| <= h) and an
// icosphere (a convex polyhedron: inside every face's plane), at random points, at
// points a hair off the surface (over faces, edges shared by two triangles and vertices
// shared by up to six), and on the surface (the tie rule: inside).
#include <gtest/gtest.h>

#include <random>

#include "sim/surface_inside.hpp"
#include "support/closed_surfaces.hpp"

namespace fracture::sim {
namespace {

using test::ClosedSurface;

// Off the surface the answer is exact: the offsets below (1e-7 of the size) are 100 times
// the on-surface tolerance (1e-9 of the diagonal), and the winding number's rounding
// (a sum of at most ~5000 atan2 terms, each within a few 1e-16) is far below 1/2.
constexpr double kOffset = 1e-7;

double signedVolume(const ClosedSurface& s) {
  double v = 0;
  for (const auto& t : s.triangles) v += s.vertices[t[0]].dot(s.vertices[t[1]].cross(s.vertices[t[2]])) / 6;
  return v;
}

bool inCube(const Vec3& p, double h) { return (p.cwiseAbs().array() <= h).all(); }

TEST(SurfaceInside, GridCubeMatchesTheAnalyticCube) {
  const double h = 0.25;  // with the grid's steps, lattice points are exact binary numbers
  const ClosedSurface cube = test::gridCube(h, 4);
  ASSERT_NEAR(signedVolume(cube), 8 * h * h * h, 1e-12);
  const SurfaceInside inside(cube.vertices, cube.triangles);
  EXPECT_NEAR(inside.tolerance(), 1e-9 * 2 * h * std::sqrt(3.0), 1e-15);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5 * h, 1.5 * h);
  int in = 0, total = 0;
  for (int k = 0; k < 4000; ++k, ++total) {
    const Vec3 p(u(rng), u(rng), u(rng));
    const bool want = inCube(p, h);
    ASSERT_EQ(inside.contains(p), want) << p.transpose();
    EXPECT_NEAR(inside.windingNumber(p), want ? 1.0 : 0.0, 1e-9) << p.transpose();
    in += want;
  }
  EXPECT_GT(in, 500);  // (2/3)^3 of the points: about 1185
  // The grid's lattice points on the surface (vertices, edge midpoints, face centres of
  // the split squares, the cube's own edges and corners), pushed a hair out and in along
  // each axis that leaves or enters the cube, and left on it.
  const double step = 2 * h / 8;  // half a grid cell: vertices, edge midpoints, centres
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j)
      for (int k = 0; k <= 8; ++k) {
        const Vec3 p(-h + i * step, -h + j * step, -h + k * step);
        if (p.cwiseAbs().maxCoeff() != h) continue;  // on the surface only
        ++total;
        EXPECT_TRUE(inside.contains(p)) << "on the surface " << p.transpose();
        for (int axis = 0; axis < 3; ++axis)
          for (const double sign : {-1.0, 1.0}) {
            Vec3 q = p;
            q[axis] += sign * kOffset * h;
            const bool want = inCube(q, h);
            ASSERT_EQ(inside.contains(q), want) << q.transpose();
            // Moved along a face it stays on the surface, where w is undefined.
            if (q.cwiseAbs().maxCoeff() != h) {
              ASSERT_NEAR(inside.windingNumber(q), want ? 1.0 : 0.0, 1e-6) << q.transpose();
            }
          }
        const Vec3 out = p * (1 + kOffset), in = p * (1 - kOffset);  // along the diagonal too
        EXPECT_FALSE(inside.contains(out)) << out.transpose();
        EXPECT_TRUE(inside.contains(in)) << in.transpose();
      }
  std::printf("grid cube: %d points, %d inside at random\n", total, in);
}

TEST(SurfaceInside, IcosphereMatchesItsFacePlanes) {
  const double r = 0.05;
  const ClosedSurface ball = test::icosphere(r, 3);  // 1280 triangles
  ASSERT_EQ(ball.triangles.size(), 1280u);
  ASSERT_GT(signedVolume(ball), 0);
  // Inscribed in the sphere, so a little less than its volume (0.86% less at this level).
  const double sphere = 4.0 / 3 * M_PI * r * r * r;
  ASSERT_LT(signedVolume(ball), sphere);
  ASSERT_GT(signedVolume(ball), 0.98 * sphere);
  const SurfaceInside inside(ball.vertices, ball.triangles);
  // The analytic inside of a convex polyhedron: behind (or on) every face's plane.
  const auto convexInside = [&](const Vec3& p) {
    for (const auto& t : ball.triangles) {
      const Vec3 &a = ball.vertices[t[0]], &b = ball.vertices[t[1]], &c = ball.vertices[t[2]];
      if ((b - a).cross(c - a).normalized().dot(p - a) > 0) return false;
    }
    return true;
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.2 * r, 1.2 * r), w(0, 1);
  for (int k = 0; k < 3000; ++k) {
    const Vec3 p(u(rng), u(rng), u(rng));
    // Skip the few points within 1e-9 r of a face plane, where the reference's own
    // rounding, not the surface test, would decide.
    bool near = false;
    for (const auto& t : ball.triangles) {
      const Vec3 &a = ball.vertices[t[0]], &b = ball.vertices[t[1]], &c = ball.vertices[t[2]];
      near |= std::abs((b - a).cross(c - a).normalized().dot(p - a)) < 1e-9 * r;
    }
    if (near) continue;
    ASSERT_EQ(inside.contains(p), convexInside(p)) << p.transpose();
  }
  // Points a hair off each triangle, over its face, its edges and its corners (where 5
  // or 6 triangles meet): the centre of a convex polyhedron sees them inside when pulled
  // towards it and outside when pushed away.
  int near = 0;
  for (const auto& t : ball.triangles) {
    const Vec3 &a = ball.vertices[t[0]], &b = ball.vertices[t[1]], &c = ball.vertices[t[2]];
    const double s = w(rng), q = w(rng) * (1 - s);
    for (const Vec3& p : {Vec3(s * a + q * b + (1 - s - q) * c), Vec3(0.5 * (a + b)), a}) {
      EXPECT_TRUE(inside.contains(p)) << "on the surface " << p.transpose();
      EXPECT_TRUE(inside.contains(p * (1 - kOffset))) << p.transpose();
      EXPECT_FALSE(inside.contains(p * (1 + kOffset))) << p.transpose();
      EXPECT_NEAR(inside.windingNumber(p * (1 - kOffset)), 1.0, 1e-6);
      EXPECT_NEAR(inside.windingNumber(p * (1 + kOffset)), 0.0, 1e-6);
      ++near;
    }
  }
  EXPECT_EQ(near, 3 * 1280);
}

// A surface wound inward has winding number -1 inside: the caller refuses it
// (requireOutwardSurface), and contains() does not count it as inside.
TEST(SurfaceInside, AnInsideOutSurfaceHasWindingNumberMinusOne) {
  ClosedSurface cube = test::gridCube(1, 1);
  for (auto& t : cube.triangles) std::swap(t[1], t[2]);
  const SurfaceInside inside(cube.vertices, cube.triangles);
  EXPECT_NEAR(inside.windingNumber(Vec3(0.1, 0.2, 0.3)), -1.0, 1e-12);
  EXPECT_FALSE(inside.contains(Vec3(0.1, 0.2, 0.3)));
  EXPECT_NEAR(inside.windingNumber(Vec3(2, 0, 0)), 0.0, 1e-12);
}

}  // namespace
}  // namespace fracture::sim
