// A dynamic sphere or box against a triangle-mesh obstacle (collide/mesh_obstacle_overlap.hpp,
// obstacle_contact.hpp): a ball dropped on a mesh tile rests at the floor's sink with
// the energy never rising out of contact; a ball on a mesh ramp rolls down it at
// 5/7 g sin(theta) (slides at g sin(theta) without friction); a ball thrown hard at a
// thin tile bounces off without tunnelling; a box dropped on the tile rests on its
// four corners at the predicted sink.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/rigid_world.hpp"

namespace fracture::collide {
namespace {

using test::dynamicBox;
using test::dynamicSphere;
using test::RigidWorld;

// A static 1 m x 1 m tile, `thickness` thick, its top at z = 0.
RigidObstacleSettings tile(double thickness) {
  RigidObstacleSettings s = test::meshObstacle(test::boxSurface(Vec3(0.5, 0.5, thickness / 2)));
  s.motion.initial.position = Vec3(0, 0, -thickness / 2);
  return s;
}

TEST(MeshObstacleContact, DroppedBallRestsOnAMeshTileAtTheFloorsSink) {
  // The ball of ObstacleContact.DroppedBallComesToRestOnTheFloor (10 cm steel, default
  // damping) on a mesh tile instead of the ground: the same law on the same cap, so the
  // same sink h sqrt(25 g r) (1%), and out of contact the energy never rises (1e-9 of
  // the drop energy: rounding).
  RigidWorld w({dynamicSphere(0.1, 7800, Vec3(0.1, -0.2, 0.15), Vec3::Zero()), tile(0.05)}, {});
  const double scale = w.body(0).mass * 9.81 * 0.05;
  double last = w.energy(), rise = 0;
  for (int i = 0; i < 60000; ++i) {
    w.step();
    if (w.contact->lastContacts() > 0) continue;
    rise = std::max(rise, w.energy() - last);
    last = w.energy();
  }
  const double sink = 0.1 - w.body(0).pose.position.z(), predicted = w.h * std::sqrt(25 * 9.81 * 0.1);
  std::printf("ball on a mesh tile: sink %.4e m (predicted %.4e), rise out of contact %.2e of m g h\n", sink,
              predicted, rise / scale);
  EXPECT_LT(rise, 1e-9 * scale);
  EXPECT_NEAR(sink, predicted, 0.01 * predicted);
  EXPECT_LT(w.body(0).pose.velocity.norm(), 1e-4);
}

TEST(MeshObstacleContact, BallRollsDownAMeshRamp) {
  // A ramp rising 0.36 m over 1 m (theta = atan 0.36 = 19.8 degrees). A 5 cm ball set on
  // its slope: with friction 0.5 (above the 2/7 tan(theta) = 0.10 rolling needs) it
  // rolls at 5/7 g sin(theta); without friction it slides at g sin(theta). The
  // acceleration is measured between 0.05 s (after the set-down) and 0.25 s; 1% covers
  // the regularized stick (v_eps 1 mm/s) and the sink. It stays on the slope: its
  // centre's height above the slope within 0.1 mm of r.
  const double theta = std::atan(0.36);
  const Vec3 n = Vec3(0.36, 0, 1).normalized(), down = Vec3(1, 0, -0.36).normalized();
  for (const double mu : {0.5, 0.0}) {
    RigidObstacleSettings ramp = test::meshObstacle(test::rampSurface(0.5, 0.3, 0.36));
    ramp.friction = mu;
    const Vec3 start = Vec3(-0.35, 0, 0.18 + 0.36 * 0.35) + 0.0502 * n;
    RigidWorld w({dynamicSphere(0.05, 7800, start, Vec3::Zero()), ramp}, {});
    double v1 = 0, off = 0;
    for (int i = 1; i <= 25000; ++i) {
      w.step();
      const RigidPose& p = w.body(0).pose;
      if (i == 5000) v1 = p.velocity.dot(down);
      if (i >= 5000) off = std::max(off, std::abs((p.position - Vec3(0, 0, 0.18)).dot(n) - 0.05));
    }
    const double a = (w.body(0).pose.velocity.dot(down) - v1) / 0.2;
    const double expected = (mu > 0 ? 5.0 / 7.0 : 1.0) * 9.81 * std::sin(theta);
    std::printf("ramp, mu %.1f: a %.5f m/s^2 (expected %.5f), off the slope by at most %.2e m, spin %.3f rad/s\n", mu,
                a, expected, off, w.body(0).pose.angularVelocity.norm());
    EXPECT_NEAR(a, expected, 0.01 * expected);
    EXPECT_LT(off, 1e-4);
    if (mu == 0) {
      EXPECT_LT(w.body(0).pose.angularVelocity.norm(), 1e-9);  // frictionless: no spin
    }
  }
}

TEST(MeshObstacleContact, FastBallBouncesOffAThinTileWithoutTunnelling) {
  // 10 m/s straight down at a 1 cm tile, undamped, at h = 1e-5 s: the contact stiffness
  // k = (0.2 / h)^2 m / (pi r^2) stops it within d^3 = 3 r v^2 / (2 omega^2), 2.7 mm
  // for r = 5 cm (psi = pi d^3 r / 3 for a shallow cap), less than the 10 mm of tile;
  // it leaves upwards at its speed (the cap's spring is conservative: 1e-3).
  RigidObstacleSettings ball = dynamicSphere(0.05, 7800, Vec3(0, 0, 0.06), Vec3(0, 0, -10));
  ball.damping = 0;
  ball.gravity = Vec3::Zero();
  RigidWorld w({ball, tile(0.01)}, {});
  double lowest = 1;
  for (int i = 0; i < 4000; ++i) {
    w.step();
    lowest = std::min(lowest, w.body(0).pose.position.z() - 0.05);
  }
  const double bound = std::cbrt(3 * 0.05 * 100 / (2 * std::pow(0.2 / w.h, 2)));
  std::printf("fast ball on a thin tile: deepest %.3e m (bound %.3e), leaves at %.5f m/s\n", -lowest, bound,
              w.body(0).pose.velocity.z());
  EXPECT_LT(-lowest, 1.02 * bound);
  EXPECT_GT(lowest, -0.01);
  EXPECT_NEAR(w.body(0).pose.velocity.z(), 10.0, 1e-3 * 10);
}

TEST(MeshObstacleContact, BoxDroppedOnAMeshTileRestsOnItsCorners) {
  // A box dropped flat from 5 mm: four corner springs of k = (0.2 / h)^2 m / 8 carry
  // m g, so each sinks d = m g / (4 k) = 2 g / omega^2 (1%: what is left of the bounces).
  RigidWorld w({dynamicBox(Vec3(0.05, 0.06, 0.04), 2000, Vec3(0.1, 0.05, 0.045), Vec3::Zero()), tile(0.05)}, {});
  w.h = 2e-5;
  for (int i = 0; i < 15000; ++i) w.step();
  const double omega = 0.2 / w.h, predicted = 2 * 9.81 / (omega * omega);
  const RigidPose& p = w.body(0).pose;
  const double sink = 0.04 - p.position.z();
  std::printf("box on a mesh tile: sink %.4e m (predicted %.4e), speed %.2e m/s\n", sink, predicted, p.velocity.norm());
  EXPECT_NEAR(sink, predicted, 0.01 * predicted);
  EXPECT_LT(p.velocity.norm(), 1e-6);
}

}  // namespace
}  // namespace fracture::collide
