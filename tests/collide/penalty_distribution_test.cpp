// Tests of the overlap penalty and its distribution to nodes
// (collide/penalty_distribution.hpp).
#include "collide/penalty_distribution.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <vector>

#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using testing::naiveInside;
using testing::Random;
using testing::randomTet;
using testing::translated;
using testing::unitRightTet;
using Eigen::Vector3d;

using testing::overlappingPairs;
using Pair = testing::TetPair;

Vector3d sum(const TetNodeVectors& f) { return f[0] + f[1] + f[2] + f[3]; }

Vector3d momentAbout(const Tet& tet, const TetNodeVectors& f, const Vector3d& o) {
  Vector3d m = Vector3d::Zero();
  for (int i = 0; i < 4; ++i) m += (tet[i] - o).cross(f[i]);
  return m;
}

// Node forces w_i f, with |w_i| <= 1 for a point in the tet: sums of four O(|f|) terms,
// and moments of terms O(|f| x |p_i - o|): 1e-12 relative leaves >1000 ulp of margin
// over the barycentric solve's rounding.
TEST(PenaltyDistribution, NodeForcesReproduceTheForceAndItsMoment) {
  Random random(8);
  for (const Pair& p : overlappingPairs(200, 61)) {
    const TetOverlap o = overlapVolume(p.a, p.b);
    const PairPenalty pen = overlapPenalty(p.a, p.b, o, 1e9);
    const double f = pen.force_on_a.norm();
    ASSERT_GT(f, 0.0);  // the pairs overlap by construction
    for (const Vector3d& origin : {Vector3d(0, 0, 0), random.point(10.0)}) {
      const double arm = (pen.point - origin).norm() + 2.0;  // 2 > any |p_i - point|
      EXPECT_NEAR((sum(pen.nodes_a) - pen.force_on_a).norm(), 0.0, 1e-12 * f);
      EXPECT_NEAR((sum(pen.nodes_b) + pen.force_on_a).norm(), 0.0, 1e-12 * f);
      const Vector3d applied = (pen.point - origin).cross(pen.force_on_a);
      EXPECT_NEAR((momentAbout(p.a, pen.nodes_a, origin) - applied).norm(), 0.0, 1e-12 * f * arm);
      EXPECT_NEAR((momentAbout(p.b, pen.nodes_b, origin) + applied).norm(), 0.0, 1e-12 * f * arm);
    }
  }
}

// The pair as a whole: the eight node forces sum to zero and their moments cancel, so
// contact changes neither linear nor angular momentum (same tolerance reasoning).
TEST(PenaltyDistribution, PairConservesMomentum) {
  for (const Pair& p : overlappingPairs(200, 62)) {
    const PairPenalty pen = overlapPenalty(p.a, p.b, overlapVolume(p.a, p.b), 3e8);
    const double f = pen.force_on_a.norm();
    const Vector3d origin(1.5, -2.0, 0.5);
    EXPECT_NEAR((sum(pen.nodes_a) + sum(pen.nodes_b)).norm(), 0.0, 1e-12 * f);
    EXPECT_NEAR((momentAbout(p.a, pen.nodes_a, origin) + momentAbout(p.b, pen.nodes_b, origin)).norm(), 0.0,
                1e-12 * f * 5.0);  // arms below 5 m: points within 2.5 m of the origin
  }
}

// The translated unit tet (see OverlapVolume.TranslatedCopyMatchesAnalyticCorner): volume
// (1-t)^3/6 and A's normal +x, so the force on A is -k (1-t)^3/6 e_x at the centroid,
// and the centroid's barycentric weights in A are those of (t,0,0) + (1-t)(1,1,1)/4.
TEST(PenaltyDistribution, TranslatedCopyGetsTheAnalyticForce) {
  const double t = 0.5, k = 2e9, s = 1 - t;
  const Tet a = unitRightTet(), b = translated(a, Vector3d(t, 0, 0));
  const PairPenalty pen = overlapPenalty(a, b, overlapVolume(a, b), k);
  const Vector3d expected(-k * s * s * s / 6, 0, 0);
  // k V ~ 4e7 N from O(1) geometry: 1e-14 relative rounding of V and of the direction.
  EXPECT_NEAR((pen.force_on_a - expected).norm(), 0.0, 1e-14 * expected.norm());
  const Vector3d c = Vector3d(t, 0, 0) + s * Vector3d::Constant(0.25);
  const Eigen::Vector4d w(1 - c.sum(), c.x(), c.y(), c.z());  // barycentric in the unit tet
  for (int i = 0; i < 4; ++i) EXPECT_NEAR((pen.nodes_a[i] - w[i] * expected).norm(), 0.0, 1e-14 * expected.norm());
}

// Damping: the translated copy with A moving at +2 m/s along x (into B) and B at rest.
// n = -e_x, v_n = v_rel.n = -2, so |f| = V (k + 2 c); moving apart at 2 m/s gives
// V (k - 2 c), clamped at 0 when c > k / 2.
TEST(PenaltyDistribution, DampingOpposesNormalApproachAndNeverPulls) {
  const double t = 0.25, s = 1 - t, v = s * s * s / 6;
  const Tet a = unitRightTet(), b = translated(a, Vector3d(t, 0, 0));
  const TetOverlap o = overlapVolume(a, b);
  const TetNodeVectors rest{Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()};
  const Vector3d u(2, 0, 0), slide(0, 3, 0);  // tangential sliding must not matter
  const TetNodeVectors approach{u + slide, u + slide, u + slide, u + slide};
  const TetNodeVectors separate{-u, -u, -u, -u};
  const PenaltyParameters par{1e6, 1e5};
  // Products of O(1) exact-ish numbers with 1e6: 1e-14 relative covers their rounding.
  EXPECT_NEAR(overlapPenalty(a, approach, b, rest, o, par).force_on_a.x(), -v * (1e6 + 2e5), 1e-14 * 1e6);
  EXPECT_NEAR(overlapPenalty(a, separate, b, rest, o, par).force_on_a.x(), -v * (1e6 - 2e5), 1e-14 * 1e6);
  EXPECT_EQ(overlapPenalty(a, separate, b, rest, o, {1e6, 1e6}).force_on_a.norm(), 0.0);
  // Moving B instead of A: only the relative velocity counts.
  const TetNodeVectors b_towards{-u, -u, -u, -u};
  EXPECT_NEAR(overlapPenalty(a, rest, b, b_towards, o, par).force_on_a.x(), -v * (1e6 + 2e5), 1e-14 * 1e6);
}

// Node velocities of a rigid motion v(x) = u + omega x x interpolate to exactly that
// field (it is linear): 1e-12 relative to |v| ~ 10 m/s covers the barycentric rounding.
TEST(PenaltyDistribution, InterpolatesALinearVelocityFieldExactly) {
  Random random(4);
  for (int trial = 0; trial < 100; ++trial) {
    const Tet t = randomTet(random, random.point(2.0), 1.0);
    const Vector3d u = random.point(3.0), omega = random.point(3.0);
    TetNodeVectors vel;
    for (int i = 0; i < 4; ++i) vel[i] = u + omega.cross(t[i]);
    const Vector3d x = random.pointIn(t);
    EXPECT_NEAR((interpolateVelocity(t, vel, x) - (u + omega.cross(x))).norm(), 0.0, 1e-12 * 30.0);
  }
}

// No overlap, no force: disjoint pairs give exactly zero node forces (never NaN).
TEST(PenaltyDistribution, ZeroForDisjointTets) {
  const Tet a = unitRightTet(), b = translated(a, Vector3d(2, 0, 0));
  const PairPenalty pen = overlapPenalty(a, b, overlapVolume(a, b), 1e9);
  EXPECT_EQ(pen.force_on_a.norm(), 0.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(pen.nodes_a[i].norm(), 0.0);
    EXPECT_EQ(pen.nodes_b[i].norm(), 0.0);
  }
}

}  // namespace
}  // namespace fracture::collide
