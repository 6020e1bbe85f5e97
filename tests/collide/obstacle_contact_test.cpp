// Rigid obstacles touching the ground and each other (collide/obstacle_contact.hpp):
// the overlap geometry against finite differences (the force is minus the gradient of
// E = k psi), a dropped ball that comes to rest, an undamped bounce that keeps its
// energy, a sliding ball that ends rolling at 5/7 of its speed, two balls that
// exchange their velocities with momentum conserved to rounding, and rolling resistance
// (a rolling ball stops where the law says, its energy never rising; two spinning balls
// keep their angular momentum).
#include "collide/mesh_obstacle_overlap.hpp"
#include "collide/obstacle_contact.hpp"
#include "support/rigid_world.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>

namespace fracture::collide {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::dynamicSphere;
using test::RigidWorld;

// Central differences of psi and V under a rigid motion of one side. psi and V are C^1
// and piecewise smooth in the pose; the stencil step 1e-6 of the size, tolerance 1e-6 of
// the scale (V for d psi, the section for dV): truncation h^2 psi''' ~ 1e-12 relative,
// rounding 1e-16 psi / h ~ 1e-10 relative.
void expectGradient(const std::function<RigidOverlap(const Vec3& move, const Vec3& turn)>& at, double size,
                    const Vec3& centre, double sign) {
  const RigidOverlap o = at(Vec3::Zero(), Vec3::Zero());
  ASSERT_GT(o.volume, 0.0);
  const double h = 1e-6 * size;
  // -dE/dx of the first side is the force k V n: dpsi/dx = -V n (sign +1 for the side
  // pushed along n, -1 for the other), and its moment about that side's centre.
  const Vec3 force = sign * o.volume * o.normal;
  const Vec3 torque = (o.point - centre).cross(force);
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 e = Vec3::Unit(axis);
    const double dpsi = (at(h * e, Vec3::Zero()).psi - at(-h * e, Vec3::Zero()).psi) / (2 * h);
    EXPECT_NEAR(dpsi, -force[axis], 1e-6 * o.volume) << "translation " << axis;
    const double dturn = (at(Vec3::Zero(), h / size * e).psi - at(Vec3::Zero(), -h / size * e).psi) / (2 * h / size);
    EXPECT_NEAR(dturn, -torque[axis], 1e-6 * o.volume * size) << "rotation " << axis;
  }
  // V grows with the depth at the rate of the section.
  const Vec3 n = sign * o.normal;
  const double dV = (at(-h * n, Vec3::Zero()).volume - at(h * n, Vec3::Zero()).volume) / (2 * h);
  EXPECT_NEAR(dV, o.area, 1e-6 * o.area + 1e-9 * size * size);
}

RigidPose turned(RigidPose p, const Vec3& move, const Vec3& turn) {
  p.position += move;
  if (turn.norm() > 0) p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * p.orientation;
  return p;
}

TEST(ObstacleContact, OverlapsAreTheGradientOfTheirPotential) {
  const Vec3 up = Vec3(0.1, -0.2, 1).normalized();
  const Vec3 c(0.3, 0.1, 0.2);
  // Sphere on a plane, shallow and past its equator.
  for (const double depth : {0.01, 0.13}) {
    const double offset = up.dot(c) - 0.1 + depth;
    expectGradient([&](const Vec3& m, const Vec3&) { return spherePlaneOverlap(c + m, 0.1, up, offset); }, 0.1, c, 1);
  }
  // Two spheres, overlapping slightly and deeply.
  for (const double apart : {0.39, 0.25}) {
    const Vec3 b = c + apart * Vec3(0.6, 0.8, 0);
    expectGradient([&](const Vec3& m, const Vec3&) { return sphereSphereOverlap(c + m, 0.3, b, 0.1); }, 0.3, c, 1);
    expectGradient([&](const Vec3& m, const Vec3&) { return sphereSphereOverlap(c, 0.3, b + m, 0.1); }, 0.3, b, -1);
  }
  // A sphere on a turned box: over a face, an edge, a corner, and with its centre inside.
  RigidPose box;
  box.position = Vec3(0, 0, 0);
  box.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  const Vec3 half(0.2, 0.3, 0.4);
  const Mat3 r = box.orientation.toRotationMatrix();
  for (const Vec3& local : {Vec3(0.05, 0.1, 0.45), Vec3(0.25, 0.1, 0.45), Vec3(0.24, 0.33, 0.43), Vec3(0.1, 0.2, 0.35)}) {
    const Vec3 s = r * local;
    expectGradient([&](const Vec3& m, const Vec3&) { return sphereBoxOverlap(s + m, 0.1, box, half); }, 0.4, s, 1);
    expectGradient([&](const Vec3& m, const Vec3& w) { return sphereBoxOverlap(s, 0.1, turned(box, m, w), half); }, 0.4,
                   box.position, -1);
  }
  // A turned box through a tilted plane, a corner down and deeper.
  for (const double offset : {-0.3, 0.0}) {
    expectGradient([&](const Vec3& m, const Vec3& w) { return boxPlaneOverlap(turned(box, m, w), half, up, offset); },
                   0.4, box.position, 1);
  }
}

TEST(ObstacleContact, MeshObstacleOverlapsAreTheGradientOfTheirPotential) {
  // A turned ramp (test::rampSurface: 1 m long, rising 0.36 m) and its signed distance.
  const auto ramp = test::rampSurface(0.5, 0.3, 0.36);
  const TriangleMeshDistance field(ramp->vertices, ramp->triangles, 0.1);
  RigidPose mesh;
  mesh.position = Vec3(0.1, -0.2, 0.05);
  mesh.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3(1, -1, 2).normalized()));
  const Mat3 r = mesh.orientation.toRotationMatrix();
  const Vec3 slope = Vec3(0.36, 0, 1).normalized();  // the slope's outward normal, mesh frame
  // A sphere over the slope (shallow, and with its centre inside), beyond the top edge
  // (the nearest point on the edge) and beyond the corner (0.5, -0.3, 0). Both sides:
  // the sphere's translation, and the mesh's motion (its pose's gradient is what a
  // scripted mesh's injected work uses).
  for (const Vec3& local : {Vec3(Vec3(0.1, 0.05, 0.144) + 0.09 * slope), Vec3(Vec3(0.1, 0.05, 0.144) - 0.02 * slope),
                            Vec3(-0.53, 0.1, 0.4), Vec3(0.53, -0.33, -0.03)}) {
    const Vec3 c = mesh.position + r * local;
    expectGradient([&](const Vec3& m, const Vec3&) { return sphereMeshOverlap(c + m, 0.1, mesh, field); }, 0.1, c, 1);
    expectGradient([&](const Vec3& m, const Vec3& w) { return sphereMeshOverlap(c, 0.1, turned(mesh, m, w), field); },
                   0.5, mesh.position, -1);
  }
  // A turned box with two corners below the slope: E / k = sum over the corners of
  // d^2 / 2, force sum d n at the corners.
  RigidPose box;
  box.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vec3(0.3, 1, 0.1).normalized())) *
                    Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), r * slope);
  box.position = mesh.position + r * (Vec3(0, 0, 0.18) + 0.047 * slope);
  const Vec3 half(0.06, 0.04, 0.05);
  const auto psi = [&](const RigidPose& b) {
    double sum = 0;
    for (const RigidOverlap& o : boxMeshCorners(b, half, mesh, field)) sum += o.psi;
    return sum;
  };
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  int corners = 0;
  for (const RigidOverlap& o : boxMeshCorners(box, half, mesh, field)) {
    if (!(o.volume > 0)) continue;
    ++corners;
    force += o.volume * o.normal;
    torque += (o.point - box.position).cross(o.volume * o.normal);
  }
  ASSERT_GE(corners, 2);
  const double h = 1e-7, size = 0.1;  // psi is quadratic in the pose: truncation ~ h^2
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 e = Vec3::Unit(axis);
    const double dx = (psi(turned(box, h * e, Vec3::Zero())) - psi(turned(box, -h * e, Vec3::Zero()))) / (2 * h);
    EXPECT_NEAR(-dx, force[axis], 1e-6 * force.norm()) << "translation " << axis;
    const double dt = (psi(turned(box, Vec3::Zero(), h / size * e)) - psi(turned(box, Vec3::Zero(), -h / size * e))) /
                      (2 * h / size);
    EXPECT_NEAR(-dt, torque[axis], 1e-6 * force.norm() * size) << "rotation " << axis;
  }
}

TEST(ObstacleContact, DroppedBallComesToRestOnTheFloor) {
  // A 10 cm steel ball dropped from 30 cm at the default damping (ratio 0.5): it bounces
  // lower each time, and after 1.5 s it rests at the static sink k V(d) = m g,
  // d = h sqrt(25 g r) for k = (0.2 / h)^2 m / (pi r^2): 50 um at h = 1e-5 s. The total
  // energy, sampled out of contact (within a contact symplectic Euler's energy
  // oscillates by O(omega h) of the contact energy), never rises, up to 1e-9 of the drop
  // energy for the rounding of the sums; the bounces lose most of it.
  GroundSettings floor;
  RigidWorld w({dynamicSphere(0.1, 7800, Vec3(0, 0, 0.3), Vec3::Zero())}, {floor});
  double last = w.energy(), rise = 0;
  const double scale = w.body(0).mass * 9.81 * 0.3;
  int bounces = 0;
  bool touching = false;
  const double start = last, rest = w.body(0).mass * 9.81 * 0.1;  // resting on the floor: m g r
  double kept = -1;
  for (int i = 0; i < 150000; ++i) {
    w.step();
    if (w.contact->lastContacts() > 0) {
      bounces += touching ? 0 : 1;
      touching = true;
      continue;
    }
    touching = false;
    const double e = w.energy();
    rise = std::max(rise, e - last);
    last = e;
    if (bounces == 1 && kept < 0) kept = (e - rest) / (start - rest);
  }
  EXPECT_LT(rise, 1e-9 * scale);
  // The first bounce keeps a few percent of the drop energy (a linear spring at damping
  // ratio 0.5 keeps exp(-2 pi zeta / sqrt(1 - zeta^2)) = 2.7%; the cap's stiffening
  // spring differs): printed, and bounded well away from 0 and 1.
  std::printf("first bounce kept %.4f of the drop energy, %d bounces\n", kept, bounces);
  EXPECT_GT(kept, 0.003);
  EXPECT_LT(kept, 0.2);
  EXPECT_LT(w.body(0).pose.velocity.norm(), 1e-4);
  const double sink = 1e-5 * std::sqrt(25 * 9.81 * 0.1);
  // V = pi d^2 (r - d/3) against pi r d^2: the small-sink formula is 0.02% off.
  EXPECT_NEAR(0.1 - w.body(0).pose.position.z(), sink, 0.01 * sink);
}

TEST(ObstacleContact, UndampedBounceKeepsItsEnergy) {
  // No damping: the ball returns to its height. Between bounces the energy is exactly
  // kinetic plus gravity; symplectic Euler keeps a modified energy within O(omega h) of
  // it during a contact (omega h <= 0.2) and gives it back after: measured 5.0e-5 of
  // m g (0.2 m) over 2 s (about six bounces), asserted below 1e-3.
  GroundSettings floor;
  RigidObstacleSettings ball = dynamicSphere(0.1, 7800, Vec3(0, 0, 0.3), Vec3::Zero());
  ball.damping = 0;
  RigidWorld w({ball}, {floor});
  const double start = w.energy(), scale = w.body(0).mass * 9.81 * 0.2;
  double drift = 0;
  for (int i = 0; i < 200000; ++i) {
    w.step();
    if (w.contact->lastContacts() == 0) drift = std::max(drift, std::abs(w.energy() - start));
  }
  std::printf("undamped bounce: largest energy error out of contact %.3e of m g r\n", drift / scale);
  EXPECT_LT(drift, 1e-3 * scale);
}

TEST(ObstacleContact, SlidingBallEndsRollingAtFiveSevenths) {
  // A solid ball set down sliding at 2 m/s without spin: friction slows it and spins it
  // up until v = w r, then it rolls at 5/7 of its start speed (angular momentum about
  // the contact point, m v0 r = m v r + (2/5) m r^2 w). 1% covers the regularized
  // stick (v_eps 1 mm/s) and the sink.
  GroundSettings floor;
  floor.friction = 0.4;
  RigidWorld w({dynamicSphere(0.1, 7800, Vec3(0, 0, 0.1), Vec3(2, 0, 0))}, {floor});
  for (int i = 0; i < 100000; ++i) w.step();  // sliding stops after v0 2/7 / (mu g) = 0.15 s
  const RigidPose& p = w.body(0).pose;
  std::printf("rolling: v %.5f m/s (5/7 v0 = %.5f), w r %.5f m/s\n", p.velocity.x(), 2.0 * 5 / 7,
              p.angularVelocity.y() * 0.1);
  EXPECT_NEAR(p.velocity.x(), 2.0 * 5 / 7, 0.01 * 2.0 * 5 / 7);
  EXPECT_NEAR(p.angularVelocity.y() * 0.1, p.velocity.x(), 0.01 * p.velocity.x());  // rolling: v = w r
}

TEST(ObstacleContact, HeadOnBallsExchangeVelocitiesAndConserveMomentum) {
  // Two equal balls in free space, the first thrown at the second. Undamped: the
  // elastic collision swaps their velocities (measured to better than 1e-5 m/s; 1e-4
  // asserted: the contact lasts ~16 steps of a nonlinear spring). Damped: they leave slower than they came. Either way the total
  // momentum is conserved to rounding (the loads are equal and opposite, applied at one
  // point on the line of centres): 1e-12 of m v.
  for (const double damping : {0.0, 0.5}) {
    RigidObstacleSettings a = dynamicSphere(0.1, 7800, Vec3(0, 0, 0), Vec3(1, 0, 0));
    RigidObstacleSettings b = dynamicSphere(0.1, 7800, Vec3(0.3, 0, 0), Vec3::Zero());
    a.gravity = b.gravity = Vec3::Zero();
    a.damping = b.damping = damping;
    RigidWorld w({a, b}, {});
    const double m = w.body(0).mass;
    for (int i = 0; i < 30000; ++i) {
      w.step();
      const Vec3 p = m * (w.body(0).pose.velocity + w.body(1).pose.velocity);
      ASSERT_NEAR((p - Vec3(m, 0, 0)).norm(), 0.0, 1e-12 * m) << "step " << i;
    }
    const double va = w.body(0).pose.velocity.x(), vb = w.body(1).pose.velocity.x();
    std::printf("head-on, damping %.1f: after %.5f and %.5f m/s\n", damping, va, vb);
    if (damping == 0) {
      EXPECT_NEAR(va, 0.0, 1e-4);
      EXPECT_NEAR(vb, 1.0, 1e-4);
    } else {
      EXPECT_GT(vb - va, 0.0);  // apart
      EXPECT_LT(vb - va, 0.5);  // slower than they met
    }
  }
}

TEST(ObstacleContact, BallThrownAtAStaticBoxBouncesBack) {
  // A ball against a fixed box's face: the normal velocity reverses (undamped: measured
  // to better than 1e-5 of its size, 1e-4 asserted); the box does not move.
  RigidObstacleSettings ball = dynamicSphere(0.1, 7800, Vec3(-0.5, 0, 0), Vec3(2, 0, 0));
  ball.gravity = Vec3::Zero();
  ball.damping = 0;
  RigidObstacleSettings box;
  box.name = "wall";
  box.shape.type = RigidShape::Type::Box;
  box.shape.halfExtents = Vec3(0.1, 1, 1);
  RigidWorld w({ball, box}, {});
  for (int i = 0; i < 40000; ++i) w.step();
  std::printf("ball off a static box: %.5f m/s\n", w.body(0).pose.velocity.x());
  EXPECT_NEAR(w.body(0).pose.velocity.x(), -2.0, 2e-4);
  EXPECT_EQ(w.obstacles[1]->pose().position, Vec3::Zero());
}

// A steel ball of r = 0.1 m (32.7 kg) set down rolling without slip at v0 on a floor
// of friction 0.5, at its static sink d = h sqrt(25 g r) (DroppedBall above), with
// mu_r on the ball. The law's couple tau = mu_r m g r and the friction that keeps it
// rolling decelerate the centre at a = (5/7) mu_r g ((7/5) m a = mu_r m g), so it stops
// after v0^2 / (2 a) (0.7135 m for v0 = 1 m/s, mu_r = 0.1; 1.43 s). Steps n, printed.
struct Roll {
  double distance = 0, time = -1, rise = 0, energy = 0, speed = 0;
};
Roll rollBall(double rolling_resistance, double v0, int steps) {
  GroundSettings floor;
  floor.friction = 0.5;
  const double r = 0.1, h = 1e-5, sink = h * std::sqrt(25 * 9.81 * r);
  RigidObstacleSettings ball = dynamicSphere(r, 7800, Vec3(0, 0, r - sink), Vec3(v0, 0, 0));
  ball.motion.initial.angularVelocity = Vec3(0, v0 / (r - sink), 0);  // v = w (r - d): no slip
  ball.rollingResistance = rolling_resistance;
  RigidWorld w({ball}, {floor});
  w.h = h;
  Roll out;
  // The contact starts at the second step (its stiffness needs a step taken) and its
  // energy counts from there.
  w.step();
  w.step();
  double last = w.energy();
  const double start = last;
  for (int i = 2; i < steps; ++i) {
    w.step();
    const double e = w.energy();
    out.rise = std::max(out.rise, e - last);
    last = e;
    if (out.time < 0 && w.body(0).pose.velocity.x() < 1e-4 * v0) out.time = w.t;
  }
  out.distance = w.body(0).pose.position.x();
  out.energy = start - last;
  out.speed = w.body(0).pose.velocity.norm() + r * w.body(0).pose.angularVelocity.norm();
  return out;
}

TEST(ObstacleContact, RollingResistanceStopsARollingBallWhereTheLawSays) {
  // Where it departs from v0^2 / (2 a): the lever is r - d, not r (d / r = 5e-4, the
  // distance 5e-4 longer); the regularized stick (v_eps 1 mm/s) lets the contact creep
  // at v_eps (5/7) mu_r / mu = 1.4e-4 m/s while it carries the friction (mu = 0.5),
  // 2e-4 m over the 1.43 s (3e-4 of the distance); the cap slows the last 5e-5 m/s
  // (2 h mu_r g / (0.4 r) of spin, times r) exponentially instead of linearly,
  // 1e-9 m. Together under 1e-3 of the distance: asserted 2e-3.
  const double mu_r = 0.1, v0 = 1.0, a = 5.0 / 7.0 * mu_r * 9.81;
  const double predicted = v0 * v0 / (2 * a), stop = v0 / a;
  const Roll r = rollBall(mu_r, v0, 180000);  // 1.8 s: past the stop
  std::printf("rolling resistance %.2f: stopped after %.5f m at %.4f s (law %.5f m at %.4f s)\n", mu_r, r.distance,
              r.time, predicted, stop);
  EXPECT_NEAR(r.distance, predicted, 2e-3 * predicted);
  EXPECT_NEAR(r.time, stop, 2e-3 * stop);
  EXPECT_LT(r.speed, 1e-4 * v0);  // at rest: neither moving nor turning
  // The energy: the couple's power is -tau |w| and friction's at most 0, but within a
  // contact symplectic Euler keeps a modified energy, not this one: the free-rolling
  // ball's (mu_r 0) rises by up to 1.3e-9 J in a step (measured). The resisted ball's
  // rises no more than that (measured: never at all), and it loses its kinetic energy
  // (7/10) m v0^2 to 1% (the sink's contact energy, 5e-3 J, is 2e-4 of it).
  const Roll free = rollBall(0, v0, 180000);
  const double m = 7800 * 4.0 / 3.0 * kPi * 1e-3, kinetic = 0.7 * m * v0 * v0;
  std::printf("largest rise per step: resisted %.3e J, free %.3e J (of %.3f J kinetic); free ball at %.5f m\n",
              r.rise, free.rise, kinetic, free.distance);
  EXPECT_LE(r.rise, std::max(free.rise, 1e-12 * kinetic));
  EXPECT_NEAR(r.energy, kinetic, 0.01 * kinetic);
  EXPECT_NEAR(free.distance, v0 * 1.8, 0.01 * v0 * 1.8);  // without it, it rolls on
}

TEST(ObstacleContact, RollingResistanceBetweenObstaclesKeepsAngularMomentum) {
  // Two dynamic balls in free space meet off-centre, both spinning: the couples on the
  // two are equal and opposite, and the contact force acts at one point on both, so
  // the total angular momentum about the origin (spins plus m x x v) and the momentum
  // are kept to rounding (1e-12 of their scale) through the contact; the couple slows
  // their relative rolling (the relative spin across the contact falls more than with
  // mu_r = 0).
  double relative[2];
  for (const double mu_r : {0.0, 0.5}) {
    RigidObstacleSettings a = dynamicSphere(0.1, 7800, Vec3(0, 0, 0), Vec3(1, 0, 0));
    RigidObstacleSettings b = dynamicSphere(0.08, 7800, Vec3(0.3, 0.05, 0), Vec3(-0.5, 0, 0));
    a.gravity = b.gravity = Vec3::Zero();
    a.motion.initial.angularVelocity = Vec3(0, 0, 20);
    b.motion.initial.angularVelocity = Vec3(3, -10, 0);
    a.friction = 0.3;
    a.rollingResistance = mu_r;
    RigidWorld w({a, b}, {});
    const auto momentum = [&](Vec3& linear) {
      Vec3 l = Vec3::Zero();
      linear = Vec3::Zero();
      for (int i = 0; i < 2; ++i) {
        const RigidBodyState& s = w.body(i);
        l += s.spin + s.mass * s.pose.position.cross(s.pose.velocity);
        linear += s.mass * s.pose.velocity;
      }
      return l;
    };
    Vec3 p0;
    const Vec3 l0 = momentum(p0);
    int touching = 0;
    for (int i = 0; i < 30000; ++i) {
      w.step();
      touching += w.contact->lastContacts() > 0;
      Vec3 p;
      const Vec3 l = momentum(p);
      ASSERT_NEAR((l - l0).norm(), 0.0, 1e-12 * l0.norm()) << "step " << i << ", mu_r " << mu_r;
      ASSERT_NEAR((p - p0).norm(), 0.0, 1e-12 * p0.norm()) << "step " << i << ", mu_r " << mu_r;
    }
    ASSERT_GT(touching, 5);
    relative[mu_r > 0] = (w.body(0).pose.angularVelocity - w.body(1).pose.angularVelocity).norm();
  }
  std::printf("relative spin after the contact: %.4f rad/s free, %.4f with mu_r 0.5\n", relative[0], relative[1]);
  EXPECT_LT(relative[1], relative[0]);
}

}  // namespace
}  // namespace fracture::collide
