// Tests of the node-penetration criterion (collide/node_penetration.hpp).
#include "collide/node_penetration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using testing::flipped;
using testing::naiveInside;
using testing::Random;
using testing::randomTet;
using testing::unitRightTet;
using Eigen::Vector3d;

// In the unit tet the point (0.1, 0.2, 0.3) is 0.1 from x = 0 (face 1, opposite e_x),
// 0.2 from y = 0 (face 2), 0.3 from z = 0 (face 3), and (1 - 0.6)/sqrt(3) = 0.23 from the
// slant (face 0). Distances of O(1) numbers: 1e-15 absolute is a few ulp.
TEST(NodePenetration, NearestFaceOfAnInteriorPoint) {
  const Vector3d x(0.1, 0.2, 0.3);
  for (const Tet& t : {unitRightTet(), flipped(unitRightTet())}) {
    const NodePenetration p = nodePenetration(x, t);
    EXPECT_TRUE(p.inside);
    EXPECT_NEAR(p.depth, 0.1, 1e-15);
    EXPECT_NEAR((p.normal - Vector3d(-1, 0, 0)).norm(), 0.0, 1e-15);
    // Only surface faces considered: without x = 0 the nearest is y = 0.
    const NodePenetration masked = nodePenetration(x, t, 0b1111u & ~(1u << p.face));
    EXPECT_NEAR(masked.depth, 0.2, 1e-15);
    EXPECT_NEAR((masked.normal - Vector3d(0, -1, 0)).norm(), 0.0, 1e-15);
  }
  EXPECT_EQ(nodePenetration(x, unitRightTet()).face, 1);
  const NodePenetration slant = nodePenetration(Vector3d(0.3, 0.3, 0.3), unitRightTet());
  EXPECT_EQ(slant.face, 0);
  EXPECT_NEAR(slant.depth, 0.1 / std::sqrt(3.0), 1e-15);
}

TEST(NodePenetration, OutsideAndBoundaryPointsDoNotPenetrate) {
  for (const Vector3d& x : {Vector3d(0.5, 0.5, 0.5), Vector3d(-0.1, 0.2, 0.2), Vector3d(0, 0.2, 0.2),
                            Vector3d(0, 0, 0)}) {
    const NodePenetration p = nodePenetration(x, unitRightTet());
    EXPECT_FALSE(p.inside);
    EXPECT_EQ(p.depth, 0.0);
    const NodePenalty f = nodePenalty(p, 1e6);
    EXPECT_EQ(f.on_node.norm(), 0.0);
    for (int i = 0; i < 4; ++i) EXPECT_EQ(f.on_tet[i].norm(), 0.0);  // zeroed, not left uninitialized
  }
}

// Random tets and interior points: inside agrees with the naive determinant test, depth
// equals the smallest of the four plane distances computed here independently, and the
// reaction on the tet's nodes has net force and moment (about any point) equal to the
// negation of the node's. Tolerances: 1e-12 relative to the force and force x arm, the
// same barycentric rounding argument as in PenaltyDistribution.
TEST(NodePenetration, ReactionNegatesForceAndMoment) {
  Random random(12);
  for (int trial = 0; trial < 200; ++trial) {
    const Tet t = randomTet(random, random.point(5.0), 1.0);
    const Vector3d x = random.pointIn(t);
    const NodePenetration p = nodePenetration(x, t);
    ASSERT_EQ(p.inside, naiveInside(t, x));
    double nearest = 1e300;
    for (int f = 0; f < 4; ++f) {
      const Vector3d& a = t[(f + 1) % 4];
      const Vector3d n = (t[(f + 2) % 4] - a).cross(t[(f + 3) % 4] - a).normalized();
      nearest = std::min(nearest, std::abs(n.dot(x - a)));
    }
    EXPECT_NEAR(p.depth, nearest, 1e-13);  // O(1) distances from 5 m-away data: ~5e-16 x 50 margin
    const NodePenalty f = nodePenalty(p, 2e7);
    const double mag = f.on_node.norm();
    EXPECT_NEAR(mag, 2e7 * p.depth, 1e-12 * mag);
    Vector3d net = Vector3d::Zero(), moment = Vector3d::Zero();
    const Vector3d o = random.point(10.0);
    for (int i = 0; i < 4; ++i) {
      net += f.on_tet[i];
      moment += (t[i] - o).cross(f.on_tet[i]);
    }
    const double arm = (x - o).norm() + 2.0;
    EXPECT_NEAR((net + f.on_node).norm(), 0.0, 1e-12 * mag);
    EXPECT_NEAR((moment + (x - o).cross(f.on_node)).norm(), 0.0, 1e-12 * mag * arm);
  }
}

// Damping on the node: moving deeper at 1 m/s through the x = 0 face (v_n = -1 along the
// normal -e_x) adds c x 1; moving out fast enough clamps the force at zero.
TEST(NodePenetration, DampingOpposesNormalMotion) {
  const NodePenetration p = nodePenetration(Vector3d(0.1, 0.2, 0.3), unitRightTet());
  const TetNodeVectors rest{Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()};
  // 1e3 x 0.1 + 50 x 1 = 150 N from exact-ish inputs: 1e-12 absolute.
  EXPECT_NEAR(nodePenalty(p, 1e3, 50.0, Vector3d(1, 0, 0), rest).on_node.x(), -150.0, 1e-12);
  EXPECT_EQ(nodePenalty(p, 1e3, 500.0, Vector3d(-1, 0, 0), rest).on_node.norm(), 0.0);
  // The same relative velocity from the tet moving instead.
  const Vector3d back(-1, 0, 0);
  EXPECT_NEAR(nodePenalty(p, 1e3, 50.0, Vector3d::Zero(), {back, back, back, back}).on_node.x(), -150.0, 1e-12);
}

}  // namespace
}  // namespace fracture::collide
