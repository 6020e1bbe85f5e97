// Box against box (collide/box_box_overlap.hpp, contact_law.hpp rigidFieldResponse,
// obstacle_contact.hpp): the overlap volume and potential against closed forms, the
// law's loads against central differences of its energy, a box dropped on a static box resting at
// the predicted sink, and two turned boxes colliding head-on with momentum and angular
// momentum conserved to rounding and the energy within symplectic Euler's bound.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "collide/box_box_overlap.hpp"
#include "support/rigid_world.hpp"

namespace fracture::collide {
namespace {

using test::dynamicBox;
using test::RigidWorld;

RigidPose pose(const Vec3& at, double angle = 0, const Vec3& axis = Vec3::UnitZ()) {
  RigidPose p;
  p.position = at;
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
  return p;
}

RigidPose moved(RigidPose p, const Vec3& move, const Vec3& turn) {
  p.position += move;
  if (turn.norm() > 0) p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * p.orientation;
  return p;
}

TEST(BoxBoxOverlap, AlignedBoxesOverlapByTheProductOfTheirIntervals) {
  // Axis-aligned boxes: V = product over the axes of the intervals' overlap, and
  // dV/dx_A along an axis is the product of the other two lengths times the rate at
  // which the overlap's interval grows with A (+1 or -1 for each end that is A's).
  // 1e-12 relative covers the pieces' rounding.
  const Vec3 ha(0.1, 0.2, 0.15), hb(0.3, 0.25, 0.2);
  const Vec3 ca(0.25, 0.1, 0.3), cb(0, 0, 0);
  const RigidFieldOverlap o = boxBoxOverlap(pose(ca), ha, pose(cb), hb);
  Vec3 lo = (ca - ha).cwiseMax(cb - hb), hi = (ca + ha).cwiseMin(cb + hb), len = hi - lo;
  EXPECT_NEAR(o.volume, len.prod(), 1e-12 * len.prod());
  for (int i = 0; i < 3; ++i) {
    const double rate = ((ca + ha)[i] < (cb + hb)[i] ? 1.0 : 0.0) - ((ca - ha)[i] > (cb - hb)[i] ? 1.0 : 0.0);
    EXPECT_NEAR(o.section[i], rate * len.prod() / len[i], 1e-12) << "axis " << i;
  }
  EXPECT_NEAR(((lo + hi) / 2 - o.centroid).norm(), 0.0, 1e-12);
  EXPECT_EQ(boxBoxOverlap(pose(Vec3(0.41, 0, 0)), ha, pose(cb), hb).volume, 0.0);  // apart
  // A small box 3 mm into a slab's top face: the slab's field is the depth below that
  // face, so psi = A d^2 / 2 and dpsi/dx_A = -V z (the box-plane potential), either
  // argument order (the slab, the deeper field, is used both times).
  const Vec3 small(0.05, 0.06, 0.04), slab(0.5, 0.4, 0.2);
  const Vec3 at(0.1, -0.05, 0.2 + 0.04 - 0.003);
  const double area = 4 * small.x() * small.y(), d = 0.003;
  for (const bool swapped : {false, true}) {
    const RigidFieldOverlap p = swapped ? boxBoxOverlap(pose(Vec3::Zero()), slab, pose(at), small)
                                        : boxBoxOverlap(pose(at), small, pose(Vec3::Zero()), slab);
    const int s = swapped ? 1 : 0;  // the small box's side
    EXPECT_NEAR(p.psi, area * d * d / 2, 1e-12 * area * d * d);
    EXPECT_NEAR((p.dPsidx[s] - Vec3(0, 0, -area * d)).norm(), 0.0, 1e-12 * area * d) << "swapped " << swapped;
    EXPECT_NEAR(p.dPsidtheta[s].norm(), 0.0, 1e-12 * area * d * 0.1) << "swapped " << swapped;  // flat: no moment
  }
}

// E and the loads of rigidFieldResponse for A and B at rest (k = 1 N/m^3: E = psi),
// checked against central differences of E under a translation and a rotation of each
// box about its centre. E is C^1 and piecewise polynomial in the pose (the field is
// continuous and piecewise linear); stencil 1e-6 of the size: truncation ~1e-12
// relative, rounding 1e-16 psi / 1e-6 ~ 1e-10 relative; tolerance 1e-6 of the force
// scale k V (the force against a face), V size for the moment.
void expectLoadsAreTheGradient(const RigidPose& a, const Vec3& ha, const RigidPose& b, const Vec3& hb,
                               const char* what) {
  RigidLawSettings law;
  law.stiffness = 1;
  const std::array<RigidSide, 2> rest{};
  const auto energy = [&](const RigidPose& pa, const RigidPose& pb) {
    return rigidFieldResponse(law, boxBoxOverlap(pa, ha, pb, hb), rest, 0).energy;
  };
  const RigidFieldOverlap o = boxBoxOverlap(a, ha, b, hb);
  ASSERT_GT(o.volume, 0.0) << what;
  const RigidWrench w = rigidFieldResponse(law, o, rest, 0);
  const double size = std::max(ha.maxCoeff(), hb.maxCoeff()), h = 1e-6 * size;
  const double scale = o.volume;  // N
  for (int side = 0; side < 2; ++side)
    for (int axis = 0; axis < 3; ++axis) {
      const Vec3 e = Vec3::Unit(axis);
      const auto at = [&](const Vec3& m, const Vec3& t) {
        return side == 0 ? energy(moved(a, m, t), b) : energy(a, moved(b, m, t));
      };
      const double dx = (at(h * e, Vec3::Zero()) - at(-h * e, Vec3::Zero())) / (2 * h);
      EXPECT_NEAR(-dx, w.force[side][axis], 1e-6 * scale) << what << ": side " << side << " translation " << axis;
      const double dt = (at(Vec3::Zero(), h / size * e) - at(Vec3::Zero(), -h / size * e)) / (2 * h / size);
      EXPECT_NEAR(-dt, w.torque[side][axis], 1e-6 * scale * size) << what << ": side " << side << " rotation " << axis;
    }
  // The loads balance: equal and opposite forces, and no net moment about the origin.
  EXPECT_EQ(w.force[0] + w.force[1], Vec3::Zero()) << what;
  const Vec3 moment = a.position.cross(w.force[0]) + w.torque[0] + b.position.cross(w.force[1]) + w.torque[1];
  EXPECT_LT(moment.norm(), 1e-14 * scale * size) << what;
}

TEST(BoxBoxContact, LoadsAreTheGradientOfTheEnergy) {
  const Vec3 ha(0.1, 0.07, 0.05), hb(0.3, 0.2, 0.1);
  // Face on face, off centre and turned about the normal.
  expectLoadsAreTheGradient(pose(Vec3(0.05, -0.03, 0.149), 0.3), ha, pose(Vec3::Zero()), hb, "face-face");
  // Edge on edge: A along x turned 45 degrees about x, B along y turned 45 degrees about y.
  const RigidPose ea = pose(Vec3(0.02, 0.01, 0.05 * std::sqrt(2.0) + 0.1 * std::sqrt(2.0) - 0.004), (std::numbers::pi / 4), Vec3::UnitX());
  expectLoadsAreTheGradient(ea, Vec3(0.1, 0.05, 0.05), pose(Vec3::Zero(), (std::numbers::pi / 4), Vec3::UnitY()),
                            Vec3(0.1, 0.1, 0.1), "edge-edge");
  // Corner on face: A's corner +ha turned straight down, 3 mm into B's top face.
  RigidPose ca;
  ca.orientation = Eigen::Quaterniond::FromTwoVectors(ha, -Vec3::UnitZ());
  ca.position = Vec3(0.03, 0.02, 0.1 + ha.norm() - 0.003);
  expectLoadsAreTheGradient(ca, ha, pose(Vec3::Zero()), hb, "corner-face");
  // Turned boxes at random, deeply and slightly overlapping.
  std::mt19937 random(14);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int i = 0; i < 40 && checked < 12; ++i) {
    RigidPose pa, pb;
    pa.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(random), Vec3(u(random), u(random), u(random)).normalized()));
    pb.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(3 * u(random), Vec3(u(random), u(random), u(random)).normalized()));
    pa.position = 0.25 * Vec3(u(random), u(random), u(random));
      if (!(boxBoxOverlap(pa, ha, pb, hb).volume > 1e-9)) continue;
    expectLoadsAreTheGradient(pa, ha, pb, hb, "turned");
    ++checked;
  }
  EXPECT_EQ(checked, 12);
}

TEST(BoxBoxContact, BoxDroppedOnAStaticBoxRestsAtThePredictedSink) {
  // A 10 x 12 x 8 cm box dropped from 5 mm onto a static slab, off its centre, at the
  // default damping. Rest: m g = k V with V = A d (A the contact face), k = omega^2 m /
  // A_max, omega = 0.2 / h: d = g A_max / (A omega^2).
  RigidObstacleSettings slab;
  slab.name = "slab";
  slab.shape.type = RigidShape::Type::Box;
  slab.shape.halfExtents = Vec3(0.5, 0.4, 0.1);
  // Friction 0.3: without it the box drifts sideways at a few um/s (3.6e-6 m/s measured
  // after 0.3 s): the pieces below the overlap's volume tolerance (1e-13 L^3 each, where
  // a Kuhn tet of the box meets the slab along an edge) are dropped unevenly, which
  // leaves ~1e-5 N of sideways force out of the ~19 N that carries the box.
  slab.friction = 0.3;
  const Vec3 half(0.05, 0.06, 0.04);
  // Either order: the slab first makes the box side 1 of the pair, and its field, the
  // slab's, comes from side 0 (boxBoxOverlap's swapped path, damper transported).
  for (const bool slab_first : {false, true}) {
    const RigidObstacleSettings box = dynamicBox(half, 2000, Vec3(0.1, -0.05, 0.1 + 0.04 + 0.005), Vec3::Zero());
    RigidWorld w(slab_first ? std::vector<RigidObstacleSettings>{slab, box} : std::vector<RigidObstacleSettings>{box, slab},
                 {});
    const int b = slab_first ? 1 : 0;
    w.h = 2e-5;
    // Out of contact the energy never rises (1e-9 of the drop energy: rounding).
    const double scale = w.body(b).mass * 9.81 * 0.005;
    double last = w.energy(), rise = 0;
    for (int i = 0; i < 15000; ++i) {  // 0.3 s
      w.step();
      if (w.contact->lastContacts() > 0) continue;
      rise = std::max(rise, w.energy() - last);
      last = w.energy();
    }
    EXPECT_LT(rise, 1e-9 * scale);
    const double area = 4 * half.x() * half.y(), largest = 0.5 * w.obstacles[b]->settings().shape.surfaceArea();
    const double omega = 0.2 / w.h, predicted = 9.81 * largest / (area * omega * omega);
    const RigidPose& p = w.body(b).pose;
    const double sink = 0.14 - p.position.z();
    std::printf("box on box (slab first %d): sink %.4e m, predicted %.4e m; speed %.2e m/s, spin %.2e %.2e %.2e rad/s\n",
                int(slab_first), sink, predicted, p.velocity.norm(), p.angularVelocity.x(), p.angularVelocity.y(),
                p.angularVelocity.z());
    // 1%: what is left of the bounces after 0.3 s (the vertical mode decays in 1 ms; the
    // distributed damper also damps the rocking).
    EXPECT_NEAR(sink, predicted, 0.01 * predicted);
    EXPECT_LT(p.velocity.norm(), 1e-6);
    EXPECT_LT(p.angularVelocity.head<2>().norm(), 1e-9);  // no rocking: the damper is a pressure
    // A turn about the normal is neither damped nor held by the friction (a point force
    // at the centroid); the sliver noise leaves 4.5e-4 rad/s of it (measured), 1e-7 m at
    // the corners.
    EXPECT_LT(std::abs(p.angularVelocity.z()), 1e-3);
    EXPECT_NEAR(p.position.x(), 0.1, 1e-6);  // no sideways push beyond the sliver noise
  }
}

TEST(BoxBoxContact, HeadOnTurnedBoxesConserveMomentumAndEnergy) {
  // Two turned boxes in free space, undamped and frictionless, the first thrown at the
  // second off its centre line: they leave with spin. Every step the total momentum and
  // angular momentum (about the origin) equal their start to rounding: the loads are
  // equal and opposite with balancing moments (boxBoxOverlap), and symplectic Euler
  // applies them at the poses before the step. Energy: symplectic Euler keeps
  // E~ = E + (h/2) F . v_rel exactly for a linear spring, and |h F . v_rel / 2| <=
  // (omega h / 2) E_rel (F v <= omega (K x^2 + m v^2) / 2), omega h <= 0.2 here: within
  // 10% of the relative kinetic energy during the contact. Out of contact E = E~ again
  // but for the steps where the contact starts and ends (the force's slope jumps there),
  // each of which leaves O((omega h)^2) of E_rel: 1% asserted after it (3e-5 measured).
  RigidObstacleSettings a = dynamicBox(Vec3(0.08, 0.05, 0.06), 2000, Vec3(-0.3, 0.03, 0.02), Vec3(2, 0, 0));
  RigidObstacleSettings b = dynamicBox(Vec3(0.1, 0.07, 0.05), 1500, Vec3(0, 0, 0), Vec3::Zero());
  a.motion.initial.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Vec3(1, 2, 0.5).normalized()));
  b.motion.initial.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3(-1, 0.5, 2).normalized()));
  a.gravity = b.gravity = Vec3::Zero();
  a.damping = b.damping = 0;
  RigidWorld w({a, b}, {});
  const auto momentum = [&] { return w.body(0).mass * w.body(0).pose.velocity + w.body(1).mass * w.body(1).pose.velocity; };
  const auto angular = [&] {
    Vec3 l = Vec3::Zero();
    for (int i = 0; i < 2; ++i) l += w.body(i).pose.position.cross(w.body(i).mass * w.body(i).pose.velocity) + w.body(i).spin;
    return l;
  };
  const Vec3 p0 = momentum(), l0 = angular();
  const double e0 = w.energy(), ma = w.body(0).mass, mb = w.body(1).mass;
  const double relative = 0.5 * ma * mb / (ma + mb) * 4.0;  // the kinetic energy of the relative motion, J
  double during = 0, after = 0, drift_p = 0, drift_l = 0;
  int contact_steps = 0;
  for (int i = 0; i < 30000; ++i) {
    w.step();
    drift_p = std::max(drift_p, (momentum() - p0).norm());
    drift_l = std::max(drift_l, (angular() - l0).norm());
    const double error = std::abs(w.energy() - e0);
    if (w.contact->lastContacts() > 0) {
      ++contact_steps;
      during = std::max(during, error);
    } else if (contact_steps > 0) {
      after = std::max(after, error);
    }
  }
  std::printf("head-on boxes: %d contact steps; |dP| %.2e, |dL| %.2e; energy error during %.3e, after %.3e of E_rel\n",
              contact_steps, drift_p / p0.norm(), drift_l / (p0.norm() * 0.3), during / relative, after / relative);
  ASSERT_GT(contact_steps, 10);
  EXPECT_LT(drift_p, 1e-13 * p0.norm());
  EXPECT_LT(drift_l, 1e-13 * p0.norm() * 0.3);  // 0.3 m: the arm's scale
  EXPECT_LT(during, 0.1 * relative);
  EXPECT_LT(after, 0.01 * relative);
  EXPECT_GT(w.body(1).pose.velocity.x(), 0.5);     // struck
  EXPECT_GT(w.body(1).pose.angularVelocity.norm(), 0.1);  // off centre: spun
}

TEST(BoxBoxContact, ScriptedBoxPushesABoxAndReportsItsWork) {
  // A scripted box moving at 1 m/s strikes a free box at rest (undamped, frictionless, no
  // gravity), flat face on flat face: an elastic collision with an infinite mass sends it
  // off at 2 m/s, and the work the script did, 2 m V^2, is reported as injected (summed
  // as h x the power at the step's start): the energy balance E - E0 - injected holds
  // after the contact to O((omega h)^2) = 1% of it (8e-4 measured, the speed 8e-4 high).
  RigidObstacleSettings pusher;
  pusher.name = "pusher";
  pusher.shape.type = RigidShape::Type::Box;
  pusher.shape.halfExtents = Vec3(0.1, 0.2, 0.2);
  pusher.motion.type = RigidMotion::Type::Linear;
  pusher.motion.initial.position = Vec3(-0.2, 0, 0);
  pusher.motion.initial.velocity = Vec3(1, 0, 0);
  pusher.gravity = Vec3::Zero();
  RigidObstacleSettings free = dynamicBox(Vec3(0.05, 0.06, 0.04), 2000, Vec3(-0.05 + 0.001, 0.02, 0.01), Vec3::Zero());
  free.gravity = Vec3::Zero();
  free.damping = 0;
  RigidWorld w({free, pusher}, {});
  const double e0 = w.energy(), m = w.body(0).mass;
  for (int i = 0; i < 5000; ++i) w.step();  // 0.05 s: apart again after ~1 ms
  const double work = w.contact->injectedWork(), balance = w.energy() - e0 - work;
  std::printf("scripted pusher: box at %.6f m/s, injected %.6f J (2 m V^2 = %.6f), balance %.2e J\n",
              w.body(0).pose.velocity.x(), work, 2 * m, balance);
  EXPECT_EQ(w.contact->lastContacts(), 0u);
  EXPECT_NEAR(w.body(0).pose.velocity.x(), 2.0, 0.01 * 2.0);
  EXPECT_NEAR(work, 2 * m, 0.01 * 2 * m);
  EXPECT_LT(std::abs(balance), 0.01 * 2 * m);
}

}  // namespace
}  // namespace fracture::collide
