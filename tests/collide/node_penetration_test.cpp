// Tests of the node-penetration criterion (collide/node_penetration.hpp).
#include "collide/node_penetration.hpp"

#include "collide/contact_law.hpp"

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
    EXPECT_EQ(p.face, -1);  // no face to push through: the node contact skips it
  }
}

// Random tets and interior points: inside agrees with the naive determinant test, depth
// equals the smallest of the four plane distances computed here independently, and the
// weights are the point's barycentric coordinates (sum w_i = 1, sum w_i p_i = x), which
// is what lets the node contact (collide/tet_node_contact.cpp) give the tet's nodes
// -w_i f, the negation of the node's force and of its moment about any point. The
// pressure law itself (nodePressure, the function the run calls) pushes with area k d.
// Tolerances: 1e-12 relative to the force and force x arm, barycentric rounding.
TEST(NodePenetration, ReactionNegatesForceAndMoment) {
  Random random(12);
  ContactLawSettings law;
  law.stiffness = 2e7;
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
    const double area = 0.01;
    const Vector3d on_node = nodePressure(law, p.depth, area, p.normal, Vector3d::Zero(), 1.0, 1e-6).force[0];
    const double mag = on_node.norm();
    EXPECT_NEAR(mag, 2e7 * p.depth * area, 1e-12 * mag);
    Vector3d net = Vector3d::Zero(), moment = Vector3d::Zero();
    const Vector3d o = random.point(10.0);
    for (int i = 0; i < 4; ++i) {
      net -= p.weights[i] * on_node;
      moment += (t[i] - o).cross(-p.weights[i] * on_node);
    }
    const double arm = (x - o).norm() + 2.0;
    EXPECT_NEAR((net + on_node).norm(), 0.0, 1e-12 * mag);
    EXPECT_NEAR((moment + (x - o).cross(on_node)).norm(), 0.0, 1e-12 * mag * arm);
  }
}

// Damping on the node (nodePressure under the paper's law: no cap): moving deeper at
// 1 m/s through the x = 0 face (v_n = -1 along the normal -e_x) adds area z x 1; moving
// out fast enough clamps the force at zero. The potential law caps z at
// 0.5 / (h area / m).
TEST(NodePenetration, DampingOpposesNormalMotion) {
  const NodePenetration p = nodePenetration(Vector3d(0.1, 0.2, 0.3), unitRightTet());
  ContactLawSettings law;
  law.law = ContactLaw::Paper;
  law.stiffness = 1e3;
  law.impedance = 50.0;
  const double area = 2.0;
  // area (1e3 x 0.1 + 50 x 1) = 300 N from exact-ish inputs: 1e-12 absolute.
  EXPECT_NEAR(nodePressure(law, p.depth, area, p.normal, Vector3d(1, 0, 0), 1.0, 1e-6).force[0].x(), -300.0, 1e-12);
  law.impedance = 500.0;
  EXPECT_EQ(nodePressure(law, p.depth, area, p.normal, Vector3d(-1, 0, 0), 1.0, 1e-6).force[0].norm(), 0.0);
  // Potential law: z = min(50, 0.5 / (h area / m)) = 0.5 / (0.1 x 2 x 1) = 2.5 at h = 0.1 s.
  law.law = ContactLaw::Potential;
  law.impedance = 50.0;
  EXPECT_NEAR(nodePressure(law, p.depth, area, p.normal, Vector3d(1, 0, 0), 1.0, 0.1).force[0].x(),
              -area * (1e3 * 0.1 + 2.5), 1e-12);
}

}  // namespace
}  // namespace fracture::collide
