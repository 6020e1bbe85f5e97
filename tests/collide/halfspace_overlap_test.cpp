// Tests of the tet / half-space overlap (collide/halfspace_overlap.hpp).
#include "collide/halfspace_overlap.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using testing::flipped;
using testing::naiveVolume;
using testing::Random;
using testing::randomTet;
using testing::transformed;
using testing::unitRightTet;
using Eigen::Vector3d;

// Every reference below is a closed-form polynomial in O(1) numbers, evaluated in a few
// operations, and the kernel does a few dozen: 1e-14 absolute is ~50 ulp of margin.
constexpr double kClosedForm = 1e-14;

// One vertex inside: {x > a} meets the unit tet T in T scaled by (1 - a) about e_x,
// volume (1 - a)^3 / 6, centroid the mean of e_x, (a,0,0), (a,1-a,0), (a,0,1-a).
TEST(HalfSpaceOverlap, OneVertexInsideIsTheScaledCorner) {
  for (double a : {0.05, 0.5, 0.99}) {
    for (const Tet& t : {unitRightTet(), flipped(unitRightTet())}) {
      const TetHalfSpaceOverlap o = halfSpaceOverlap(t, Vector3d(-1, 0, 0), -a);
      const double s = 1 - a;
      EXPECT_EQ(o.vertices_inside, 1);
      EXPECT_NEAR(o.volume, s * s * s / 6, kClosedForm);
      EXPECT_NEAR((o.centroid - Vector3d((1 + 3 * a) / 4, s / 4, s / 4)).norm(), 0.0, kClosedForm);
      EXPECT_NEAR((o.normal - Vector3d(-1, 0, 0)).norm(), 0.0, 0.0);  // exactly the unit normal
    }
  }
}

// Two inside: {x + y < s}, 0 < s < 1, keeps vertices 0 and e_z. With u = x + y, the slice
// at u is a segment of length u (in x) times [0, 1 - u] (in z), so
//   V = int_0^s u (1 - u) du = s^2/2 - s^3/3,
//   M_x = M_y = int_0^s (u^2/2)(1 - u) du = s^3/6 - s^4/8,
//   M_z = int_0^s u (1 - u)^2 / 2 du = s^2/4 - s^3/3 + s^4/8.
TEST(HalfSpaceOverlap, TwoVerticesInsideMatchesTheSliceIntegral) {
  for (double s : {0.1, 0.5, 0.9}) {
    // The normal's length must not matter: (2, 2, 0).x < 2 s is the same half-space.
    const TetHalfSpaceOverlap o = halfSpaceOverlap(unitRightTet(), Vector3d(2, 2, 0), 2 * s);
    const double v = s * s / 2 - s * s * s / 3;
    const double mx = s * s * s / 6 - s * s * s * s / 8;
    const double mz = s * s / 4 - s * s * s / 3 + s * s * s * s / 8;
    EXPECT_EQ(o.vertices_inside, 2);
    EXPECT_NEAR(o.volume, v, kClosedForm);
    EXPECT_NEAR((o.centroid - Vector3d(mx, mx, mz) / v).norm(), 0.0, 10 * kClosedForm / v);
    EXPECT_NEAR((o.normal - Vector3d(1, 1, 0) / std::sqrt(2.0)).norm(), 0.0, kClosedForm);
  }
}

// Three inside: {x < a} is T minus the corner of the first test, so volume
// 1/6 - (1 - a)^3/6 and moment (1/6) c_T - ((1 - a)^3/6) c_corner, c_T = (1,1,1)/4.
TEST(HalfSpaceOverlap, ThreeVerticesInsideIsTheTetMinusTheCorner) {
  for (double a : {0.01, 0.5, 0.95}) {
    const TetHalfSpaceOverlap o = halfSpaceOverlap(unitRightTet(), Vector3d(1, 0, 0), a);
    const double s = 1 - a, corner = s * s * s / 6;
    const Vector3d c_corner((1 + 3 * a) / 4, s / 4, s / 4);
    const double v = 1.0 / 6 - corner;
    EXPECT_EQ(o.vertices_inside, 3);
    EXPECT_NEAR(o.volume, v, kClosedForm);
    EXPECT_NEAR((o.centroid - (Vector3d::Constant(0.25) / 6 - corner * c_corner) / v).norm(), 0.0,
                10 * kClosedForm / v);
  }
}

TEST(HalfSpaceOverlap, NoneOrAllInside) {
  const Tet t = unitRightTet();
  const TetHalfSpaceOverlap none = halfSpaceOverlap(t, Vector3d(0, 0, 1), -0.5);
  EXPECT_EQ(none.volume, 0.0);
  EXPECT_EQ(none.vertices_inside, 0);
  // Touching the plane with a face (z = 0 face on the plane z = 0, tet above): no volume.
  EXPECT_EQ(halfSpaceOverlap(t, Vector3d(0, 0, 1), 0.0).volume, 0.0);
  const TetHalfSpaceOverlap all = halfSpaceOverlap(t, Vector3d(0, 0, 1), 2.0);
  EXPECT_NEAR(all.volume, 1.0 / 6, kClosedForm);
  EXPECT_NEAR((all.centroid - Vector3d::Constant(0.25)).norm(), 0.0, kClosedForm);
  // A zero normal is no half-space: nothing, and finite.
  EXPECT_EQ(halfSpaceOverlap(t, Vector3d::Zero(), 1.0).volume, 0.0);
}

// The volume is continuous as the plane sweeps through a vertex (the case split changes
// there): planes at z = 1 -+ 1e-9 differ by the tip {z > 1 - 1e-9} n T, of volume
// (1e-9)^3 / 6, and the plane x + y + z = 1e-9 cuts a corner of volume (1e-9)^3 / 6. The
// bounds, 1e-15, are rounding of the 1/6-sized whole and would catch a jump of a case.
TEST(HalfSpaceOverlap, ContinuousAcrossVertices) {
  const Tet t = unitRightTet();
  const Vector3d n(0, 0, 1);
  EXPECT_NEAR(halfSpaceOverlap(t, n, 1 - 1e-9).volume, halfSpaceOverlap(t, n, 1 + 1e-9).volume, 1e-15);
  EXPECT_NEAR(halfSpaceOverlap(t, n, 1 + 1e-9).volume, 1.0 / 6, 1e-15);
  EXPECT_NEAR(halfSpaceOverlap(t, Vector3d(1, 1, 1), 1e-9).volume, 0.0, 1e-15);
}

// Random tets and planes against Monte Carlo (4 standard errors, fixed seed; see
// OverlapVolume.RandomPairsMatchMonteCarlo for the estimator), and the complement
// identity |T n H| + |T n H'| = |T| for the opposite half-space H' (to rounding, 1e-14
// relative).
TEST(HalfSpaceOverlap, RandomPlanesMatchMonteCarloAndComplement) {
  Random random(77);
  constexpr int kSamples = 100000;
  for (int trial = 0; trial < 20; ++trial) {
    const Tet t = randomTet(random, random.point(3.0), 1.0);
    const Vector3d n = random.point(1.0);
    const double offset = n.dot(random.pointIn(t));
    const TetHalfSpaceOverlap o = halfSpaceOverlap(t, n, offset);
    const TetHalfSpaceOverlap rest = halfSpaceOverlap(t, -n, -offset);
    const double v = naiveVolume(t);
    EXPECT_NEAR(o.volume + rest.volume, v, 1e-14 * v);
    EXPECT_NEAR(((o.volume * o.centroid + rest.volume * rest.centroid) / v - vertexMean(t)).norm(), 0.0, 1e-13);
    int hits = 0;
    Vector3d sum = Vector3d::Zero(), sum_sq = Vector3d::Zero();
    for (int k = 0; k < kSamples; ++k) {
      const Vector3d x = random.pointIn(t);
      if (!(n.dot(x) < offset)) continue;
      ++hits;
      sum += x;
      sum_sq += x.cwiseProduct(x);
    }
    ASSERT_GT(hits, 0);  // the plane passes through an interior point
    const double p = static_cast<double>(hits) / kSamples;
    EXPECT_NEAR(o.volume, v * p, 4 * v * std::sqrt(p * (1 - p) / kSamples));
    const Vector3d mean = sum / hits;
    const Vector3d sd = (sum_sq / hits - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(o.centroid[d], mean[d], 4 * sd[d] / std::sqrt(hits) + 1e-12);
  }
}

// A rigid motion of tet and plane together moves the centroid with it and keeps the
// volume (1e-12 relative: inputs up to 20 m away carry 20x more rounding than O(1) ones).
TEST(HalfSpaceOverlap, InvariantUnderRigidMotion) {
  Random random(5);
  for (int trial = 0; trial < 50; ++trial) {
    const Tet t = randomTet(random, Vector3d::Zero(), 1.0);
    const Vector3d n = random.point(1.0).normalized();
    const double offset = n.dot(random.pointIn(t));
    const Eigen::Matrix3d r = random.rotation();
    const Vector3d shift = random.point(20.0);
    const TetHalfSpaceOverlap o = halfSpaceOverlap(t, n, offset);
    const TetHalfSpaceOverlap m = halfSpaceOverlap(transformed(t, r, shift), r * n, offset + (r * n).dot(shift));
    EXPECT_NEAR(m.volume, o.volume, 1e-12 * naiveVolume(t));
    EXPECT_NEAR((m.centroid - (r * o.centroid + shift)).norm(), 0.0, 1e-12 * (1 + shift.norm()));
    EXPECT_NEAR((m.normal - r * o.normal).norm(), 0.0, 1e-14);
  }
}

}  // namespace
}  // namespace fracture::collide
