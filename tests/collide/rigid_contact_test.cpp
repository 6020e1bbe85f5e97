// Rigid obstacles and projectiles (collide/rigid_contact.hpp, rigid_motion.hpp): a box's
// exact overlap force, a dynamic sphere's rebound and momentum balance, a scripted
// pendulum's path.
#include "collide/rigid_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "collide/contact_scenes.hpp"
#include "sim/fixed_region.hpp"

namespace fracture::collide {
namespace {

using testing::blockBody;

RigidObstacleSettings sphereSettings(double radius, RigidMotion::Type type) {
  RigidObstacleSettings s;
  s.name = "ball";
  s.shape.type = RigidShape::Type::Sphere;
  s.shape.radius = radius;
  s.motion.type = type;
  return s;
}

TEST(RigidContact, StaticBoxPressForceIsExactOverlapVolume) {
  // A block sunk d into the top of a static (turned about z, so its faces are not aligned
  // with the mesh's) box: the force is k x the overlap volume, k A d, whatever the mesh.
  const double k = 1e8, d = 0.004, side = 0.1;
  const sim::Material mat = test::testMaterial();
  RigidObstacleSettings s;
  s.shape.type = RigidShape::Type::Box;
  s.shape.halfExtents = Vec3(0.5, 0.5, 0.25);
  s.motion.initial.position = Vec3(0.05, 0.05, -0.25);
  s.motion.initial.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  s.stiffness = k;
  s.law = ContactLaw::Paper;  // k V: the paper law's force (docs/contact.md)
  double forces[2];
  for (const int n : {2, 3}) {
    std::vector<sim::Body> bodies;
    bodies.push_back(blockBody("block", n, n + 1, n, Vec3(side, side, side), mat, Vec3(0, 0, -d)));
    RigidContact box(s);
    sim::NodeForces f(1, std::vector<Vec3>(bodies[0].mesh.nodeCount(), Vec3::Zero()));
    box.addForces(bodies, 0, f);
    Vec3 total = Vec3::Zero();
    for (const Vec3& x : f[0]) total += x;
    const double expected = k * side * side * d;
    // The volumes are exact (six Kuhn tets). The direction is not exactly z at the rim:
    // there the block's side faces, sunk d into the box, add a sideways area d h to an
    // element's normal against ~h^2 from the top and bottom faces, a tilt of a few
    // degrees on the outer elements that the opposite rim cancels only in the sum's
    // sideways part. Measured 0.6% and 1.5% short and 1% sideways: bounds 3% and 2%.
    EXPECT_NEAR(total.z(), expected, 0.03 * expected) << n;
    EXPECT_NEAR(std::hypot(total.x(), total.y()), 0.0, 0.02 * expected) << n;
    // The reaction on the box is the negation (1e-12: rounding of the sums).
    EXPECT_NEAR((box.reactionForce() + total).norm(), 0.0, 1e-12 * expected);
    forces[n - 2] = total.z();
  }
  EXPECT_NEAR(forces[0], forces[1], 0.05 * forces[0]);  // the 5% between meshings
}

TEST(RigidContact, DynamicSphereDroppedOnFixedBlockRebounds) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 2;
  sim::World w;
  w.bodies.push_back(blockBody("block", 4, 4, 2, Vec3(0.2, 0.2, 0.1), mat, Vec3(-0.1, -0.1, -0.1)));
  sim::FixedRegion bottom;
  bottom.kind = sim::FixedRegion::Kind::BelowPlane;
  bottom.planeNormal = Vec3::UnitZ();
  bottom.planeOffset = -0.099;
  ASSERT_GT(sim::fixNodes(w.bodies[0].mesh, bottom), 0u);
  RigidObstacleSettings s = sphereSettings(0.05, RigidMotion::Type::Dynamic);
  s.motion.initial.position = Vec3(0.01, 0, 0.052);
  s.motion.initial.velocity = Vec3(0, 0, -2);
  s.motion.mass = 7800 * s.shape.volume();  // steel, 4.1 kg
  s.gravity = w.gravity;
  w.externalForces.push_back(std::make_unique<RigidContact>(s));
  w.initialize();
  const auto& ball = static_cast<const RigidContact&>(*w.externalForces[0]);
  double lowest = INFINITY;
  while (w.time < 0.08) {
    w.step();
    lowest = std::min(lowest, ball.pose().position.z());
  }
  // It came down into the block and went back up: rebound speed well above zero (the
  // soft block returns part of the 8 J; 0.2 m/s is 10% of the impact speed).
  EXPECT_LT(lowest, 0.05);
  EXPECT_GT(ball.pose().velocity.z(), 0.2);
  EXPECT_GT(ball.pose().position.z(), lowest + 0.005);
}

TEST(RigidContact, SphereHittingFreeBlockConservesMomentum) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 2;
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(blockBody("block", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3::Zero()));
  RigidObstacleSettings s = sphereSettings(0.04, RigidMotion::Type::Dynamic);
  s.motion.initial.position = Vec3(-0.041, 0.06, 0.03);  // off-centre: spins the block
  s.motion.initial.velocity = Vec3(3, 0, 0.5);
  s.motion.initial.angularVelocity = Vec3(0, 0, 20);
  s.motion.mass = 2.0;
  s.friction = 0.5;  // friction too: its reaction must balance as well
  s.gravity = Vec3::Zero();
  w.externalForces.push_back(std::make_unique<RigidContact>(s));
  w.initialize();
  const auto& ball = static_cast<const RigidContact&>(*w.externalForces[0]);
  const Vec3 o(0.05, 0.05, 0.05);
  const auto momenta = [&] {
    const RigidBodyState& r = ball.state();
    const Vec3 p = testing::linearMomentum(w) + r.mass * r.pose.velocity;
    const Vec3 l = testing::angularMomentum(w, o) + (r.pose.position - o).cross(r.mass * r.pose.velocity) + r.spin;
    return std::pair{p, l};
  };
  const auto [p0, l0] = momenta();
  const double pScale = 2.0 * 3.04, lScale = pScale * 0.1 + ball.state().spin.norm();
  long long touching = 0;
  while (w.time < 0.04) {
    w.step();
    touching += ball.reactionForce().norm() > 0;
  }
  ASSERT_GT(touching, 25);  // many steps in contact (50 measured)
  const auto [p1, l1] = momenta();
  // Equal and opposite forces at one point, both sides integrated by symplectic Euler
  // from the same state: exact up to rounding; 1e-9 relative is the bound.
  EXPECT_LT((p1 - p0).norm(), 1e-9 * pScale);
  EXPECT_LT((l1 - l0).norm(), 1e-9 * lScale);
}

TEST(RigidContact, KinematicPendulumFollowsItsPathExactly) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  sim::World w;
  w.gravity = Vec3::Zero();  // the wall floats; the pendulum's own g is set below
  w.bodies.push_back(blockBody("wall", 2, 4, 4, Vec3(0.05, 0.2, 0.2), mat, Vec3(0.02, -0.1, -0.1)));
  RigidObstacleSettings s = sphereSettings(0.05, RigidMotion::Type::Pendulum);
  s.motion.pivot = Vec3(0, 0, 1.0);
  s.motion.length = 1.0;
  s.motion.angle = -0.3;  // released on the -x side, swings into the wall at +x
  s.gravity = Vec3(0, 0, -9.81);
  w.externalForces.push_back(std::make_unique<RigidContact>(s));
  // The wall starts at rest in zero gravity: the monitor's energy scale would be zero and
  // any rounding would trip it (the injected work is what this test looks at instead).
  w.monitor.energyCheckInterval = 0;
  w.initialize();
  const auto& ball = static_cast<const RigidContact&>(*w.externalForces[0]);
  const double period = 2 * M_PI * std::sqrt(1.0 / 9.81);
  double hit = 0;
  while (w.time < 0.3 * period) {
    w.step();
    hit = std::max(hit, ball.reactionForce().norm());
    const RigidPose expected = scriptedPose(s.motion, s.gravity, w.time);
    // The obstacle's pose is the script's at the current time, bit for bit, whatever
    // it hit (the reaction never moves a kinematic obstacle).
    ASSERT_EQ(ball.pose().position, expected.position);
  }
  EXPECT_GT(hit, 0.0);  // it did strike the wall
  EXPECT_GT(ball.injectedWork(), 0.0);  // and did work on it
  // The script itself: at a quarter period the ball hangs straight down, 1 m below the
  // pivot, moving at theta0 w L (1e-12: rounding of sin/cos near pi/2).
  const RigidPose bottom = scriptedPose(s.motion, s.gravity, period / 4);
  EXPECT_NEAR((bottom.position - Vec3(0, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(bottom.velocity.x(), 0.3 * std::sqrt(9.81), 1e-12);
  for (double t : {0.0, 0.1, 0.37})
    EXPECT_NEAR((scriptedPose(s.motion, s.gravity, t).position - s.motion.pivot).norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace fracture::collide

namespace fracture::collide {
namespace {

// A closed box surface of 12 triangles, outward, centred on the origin.
std::shared_ptr<TriangleSurfaceShape> boxSurface(const Vec3& half) {
  auto s = std::make_shared<TriangleSurfaceShape>();
  for (int c = 0; c < 8; ++c)
    s->vertices.push_back(Vec3(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z()));
  // Each face as two triangles, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s->triangles.push_back({q[0], q[1], q[2]});
    s->triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

TEST(TriangleMeshDistance, SignedDistanceToABoxSurface) {
  const auto box = boxSurface(Vec3(1, 2, 3));
  TriangleMeshDistance d(box->vertices, box->triangles, 0.5);
  TriangleMeshDistance::Hit hit;
  // 0.2 inside the top face: depth 0.2 along +z (1e-15: 3 - 2.8 is not exact in binary).
  ASSERT_TRUE(d.nearest(Vec3(0.3, -0.5, 2.8), hit));
  EXPECT_NEAR(hit.signedDistance, -0.2, 1e-15);
  EXPECT_EQ(hit.normal, Vec3(0, 0, 1));
  // 0.1 outside a side face: positive.
  ASSERT_TRUE(d.nearest(Vec3(1.1, 0, 0), hit));
  EXPECT_NEAR(hit.signedDistance, 0.1, 1e-15);
  // Outside near a convex edge: nearest the edge, positive, distance sqrt(0.02).
  ASSERT_TRUE(d.nearest(Vec3(1.1, 2.1, 0), hit));
  EXPECT_NEAR(hit.signedDistance, std::sqrt(0.02), 1e-15);
  // Beyond the reach (1.0 deep, reach 0.5): not found.
  EXPECT_FALSE(d.nearest(Vec3(0, 0, 0), hit));
}

TEST(RigidContact, StaticMeshPressForceIsPressureTimesArea) {
  // A block sunk d into a static triangle-mesh table: every bottom node is d deep, and
  // the areas that face the table sum to the bottom's area, so the force is k A d; the
  // block's sides, edge-on to the table, add nothing.
  const double k = 1e8, d = 0.002, side = 0.1;
  const sim::Material mat = test::testMaterial();
  RigidObstacleSettings s;
  s.name = "table";
  s.shape.type = RigidShape::Type::Mesh;
  s.shape.surface = boxSurface(Vec3(0.5, 0.5, 0.25));
  s.shape.radius = Vec3(0.5, 0.5, 0.25).norm();
  s.motion.initial.position = Vec3(0.05, 0.05, -0.25);
  s.stiffness = k;
  for (const int n : {2, 3}) {
    std::vector<sim::Body> bodies;
    bodies.push_back(blockBody("block", n, n + 1, n, Vec3(side, side, side), mat, Vec3(0, 0, -d)));
    RigidContact table(s);
    sim::NodeForces f(1, std::vector<Vec3>(bodies[0].mesh.nodeCount(), Vec3::Zero()));
    table.addForces(bodies, 0, f);
    Vec3 total = Vec3::Zero();
    for (const Vec3& x : f[0]) total += x;
    const double expected = k * side * side * d;
    // Exact up to rounding of the area sums (1e-9 relative).
    EXPECT_NEAR(total.z(), expected, 1e-9 * expected) << n;
    EXPECT_NEAR(std::hypot(total.x(), total.y()), 0.0, 1e-9 * expected) << n;
  }
}

}  // namespace
}  // namespace fracture::collide
