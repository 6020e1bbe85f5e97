// The restitution damper (collide/restitution.hpp): its closed form against an integrated
// spring, its node forces as a rigid load, and the rebound it gives a block on the ground.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "collide/contact_scenes.hpp"
#include "collide/ground_contact.hpp"
#include "collide/contact_bounds.hpp"
#include "collide/restitution.hpp"
#include "collide/tet_contact.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;
using testing::blockBody;

// A unit mass on a unit spring, released at depth 1 at rest, pushed out by (y + 2 zeta
// y')+ while it separates (y' < 0): RK4 at 1e-5 until it leaves (y <= 0); the speed then.
double integratedRestitution(double zeta) {
  auto accel = [zeta](double y, double v) { return -std::max(0.0, y + 2 * zeta * v); };
  double y = 1, v = 0;
  const double h = 1e-5;
  while (y > 0) {
    const double k1y = v, k1v = accel(y, v);
    const double k2y = v + 0.5 * h * k1v, k2v = accel(y + 0.5 * h * k1y, v + 0.5 * h * k1v);
    const double k3y = v + 0.5 * h * k2v, k3v = accel(y + 0.5 * h * k2y, v + 0.5 * h * k2v);
    const double k4y = v + h * k3v, k4v = accel(y + h * k3y, v + h * k3v);
    y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return -v;  // the spring released from depth 1 at rest: an undamped exit speed of 1
}

TEST(Restitution, ClosedFormIsTheIntegratedSpringWithADamperOnlyWhileItSeparates) {
  // RK4's error at h = 1e-5 is ~1e-15 per unit time; the kink where the clamp engages is
  // a continuous force, so the exit speed is good to well below 1e-6.
  for (double zeta : {0.05, 0.3, 0.7, 0.999, 1.0, 1.001, 1.5, 4.0, 20.0}) {
    const double closed = restitutionOfDampingRatio(zeta);
    EXPECT_NEAR(closed, integratedRestitution(zeta), 1e-6) << "zeta " << zeta;
  }
  EXPECT_EQ(restitutionOfDampingRatio(0), 1.0);
  EXPECT_NEAR(restitutionOfDampingRatio(1), std::exp(-1.0), 1e-12);
}

TEST(Restitution, DampingRatioInvertsTheClosedFormAndFallsWithRestitution) {
  double previous = 0;
  for (double e : {0.99, 0.9, 0.7, 0.5, 0.3, 0.1, 0.01}) {
    const double zeta = dampingRatioForRestitution(e);
    EXPECT_NEAR(restitutionOfDampingRatio(zeta), e, 1e-12) << "e " << e;
    EXPECT_GT(zeta, previous) << "e " << e;
    previous = zeta;
  }
  EXPECT_EQ(dampingRatioForRestitution(1), 0.0);
  EXPECT_TRUE(std::isinf(dampingRatioForRestitution(0)));
}

// A 3x2x2 block turning and moving, with a contact load at one corner of its base.
sim::Body movingBlock(const Vec3& velocity, const Vec3& spin) {
  sim::Body b = blockBody("b", 3, 2, 2, Vec3(0.06, 0.04, 0.04), test::testMaterial(), Vec3(0, 0, 0));
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n)
    b.mesh.velocity[n] = velocity + spin.cross(b.mesh.world[n] - Vec3(0.03, 0.02, 0.02));
  return b;
}

TEST(Restitution, NodeForcesAreARigidLoadOpposingTheRebound) {
  // Leaving the ground (v_z > 0), spinning, pushed up at the corner (0, 0, 0).
  sim::Body b = movingBlock(Vec3(0.3, -0.1, 0.5), Vec3(1, -2, 0.5));
  const sim::TetMesh& m = b.mesh;
  Restitution r(0.3);
  r.begin(b);
  const Vec3 point(0.001, 0.002, 0);
  r.add(0, Vec3(0, 0, 5.0), point, 1e-4);
  std::vector<Vec3> f(m.nodeCount(), Vec3::Zero());
  ASSERT_EQ(r.apply(b, 1e9, 1e-5, f), 1);
  double mass = 0;
  Vec3 centre = Vec3::Zero(), net = Vec3::Zero(), moment = Vec3::Zero();
  double power = 0, scale = 0;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    mass += m.mass[n];
    centre += m.mass[n] * m.world[n];
  }
  centre /= mass;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    net += f[n];
    moment += (m.world[n] - centre).cross(f[n]);
    power += f[n].dot(m.velocity[n]);
    scale += f[n].norm();
  }
  // The load J = -q n at the contact point: along -z, its moment about the centre
  // (point - centre) x J, to the rounding of a sum over 72 nodes (1e-14 of the scale).
  ASSERT_GT(-net.z(), 0);
  EXPECT_LE(-net.z(), 5.0);  // never more than the contact's own push
  EXPECT_LT(net.head<2>().norm(), 1e-14 * scale);
  EXPECT_LT((moment - (point - centre).cross(net)).norm(), 1e-14 * scale * 0.1);
  // It only dissipates: its power is -q v_n.
  EXPECT_LT(power, 0);
  // Every node gets the same rigid acceleration field a0 + alpha x (x - c): fitted from
  // three nodes, the rest agree to rounding.
  const Vec3 a0 = f[0] / m.mass[0];
  for (std::size_t n = 1; n < m.nodeCount(); ++n) {
    const Vec3 a = f[n] / m.mass[n];
    EXPECT_LT(std::abs((a - a0).dot(m.world[n] - m.world[0])), 1e-12 * a.norm() * 0.1)
        << "node " << n << ": a rigid field's differences are perpendicular to the offsets";
  }
}

TEST(Restitution, NoForceWhileApproachingOnAFixedPieceOrWhenOff) {
  std::vector<Vec3> f;
  {
    sim::Body b = movingBlock(Vec3(0, 0, -0.5), Vec3::Zero());  // approaching the ground
    Restitution r(0.3);
    r.begin(b);
    r.add(0, Vec3(0, 0, 5.0), Vec3(0.001, 0.002, 0), 1e-4);
    f.assign(b.mesh.nodeCount(), Vec3::Zero());
    EXPECT_EQ(r.apply(b, 1e9, 1e-5, f), 0);
  }
  {
    sim::Body b = movingBlock(Vec3(0, 0, 0.5), Vec3::Zero());
    b.mesh.fixed[5] = 1;  // a pinned node: the piece has no rigid motion to damp
    Restitution r(0.3);
    r.begin(b);
    r.add(0, Vec3(0, 0, 5.0), Vec3(0.001, 0.002, 0), 1e-4);
    EXPECT_EQ(r.apply(b, 1e9, 1e-5, f), 0);
  }
  {
    sim::Body b = movingBlock(Vec3(0, 0, 0.5), Vec3::Zero());
    Restitution r(1.0);
    EXPECT_FALSE(r.active());
  }
  for (const Vec3& x : f) EXPECT_EQ(x, Vec3::Zero());
}

// A 5 cm block falls flat at 1 m/s, without gravity, onto a ground 100 times softer than
// the block (so the block moves as a rigid body on the linear spring k A of its base: the
// closed form's setting), with no other damping and no friction; its centre's speed after
// it leaves, over the speed before.
double measuredRestitution(double restitution, double* energy_kept) {
  sim::Material mat = test::testMaterial(1e6, 0.25, 1000);
  mat.psi = 0;
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(blockBody("b", 2, 2, 2, Vec3(0.05, 0.05, 0.05), mat, Vec3(0, 0, 1e-3), Vec3(0, 0, -1)));
  GroundSettings g;
  g.damping = 0;
  g.stiffness = (mat.lambda + 2 * mat.mu) / 0.05 / 100;  // N/m^3: the block's E / L over 100
  g.restitution = restitution;
  w.externalForces.push_back(std::make_unique<GroundContact>(g));
  w.initialize();
  const double start = w.energies().total();
  while (w.time < 0.2) w.step();
  *energy_kept = w.energies().total() / start;
  return testing::bodyVelocity(w.bodies[0]).z() / 1.0;
}

TEST(Restitution, ABlockOnASoftGroundReboundsAtTheRestitutionAsked) {
  // Measured: e 1 -> 1.0000, 0.7 -> 0.7011, 0.3 -> 0.3008 (this test's print). What
  // separates them from the closed form: the block's own vibration (its lowest mode ~16x
  // the contact's frequency) and the step (omega h ~ 0.01), each below a percent: 0.01.
  for (double e : {1.0, 0.7, 0.3}) {
    double kept = 0;
    const double measured = measuredRestitution(e, &kept);
    std::printf("restitution %.2f: rebound %.4f, energy kept %.4f\n", e, measured, kept);
    EXPECT_NEAR(measured, e, 0.01) << "asked " << e;
    // The energy left is the rebound's kinetic energy, e^2 of the start's (the block's
    // vibration holds a little more: 0.01).
    EXPECT_NEAR(kept, e * e, 0.01) << "asked " << e;
  }
}

// Two 5 cm blocks meet head on at 1 m/s each, without gravity, through body-body contact
// at a third of the automatic stiffness, no other damping, no friction; `offset` m sideways
// (a glancing hit that also turns them), the pair moved by `shift`. Relative speed along x
// after over before.
struct PairRun {
  double rebound = 0;
  double momentumError = 0, angularError = 0;  // over their scales
};
PairRun pairRun(double restitution, double offset, const Vec3& shift = Vec3::Zero()) {
  sim::Material mat = test::testMaterial(1e6, 0.25, 1000);
  mat.psi = 0;
  sim::World w;
  w.gravity = Vec3::Zero();
  const Vec3 size(0.05, 0.05, 0.05);
  w.bodies.push_back(blockBody("a", 2, 2, 2, size, mat, shift, Vec3(1, 0, 0)));
  w.bodies.push_back(blockBody("b", 2, 2, 2, size, mat, shift + Vec3(0.051, offset, 0), Vec3(-1, 0, 0)));
  TetContactSettings c;
  c.damping = 0;
  c.restitution = restitution;
  c.stiffness = automaticPotentialStiffness(w.bodies[0]) / 3;
  w.externalForces.push_back(std::make_unique<TetContact>(c));
  w.initialize();
  const Vec3 about = shift + Vec3(0.05, 0.02, 0.02);
  const Vec3 p0 = testing::linearMomentum(w), l0 = testing::angularMomentum(w, about);
  const double pScale = 2 * 0.125 * 1.0;  // sum of m |v|: two 0.125 kg blocks at 1 m/s
  while (w.time < 0.2) w.step();
  PairRun r;
  r.rebound = (testing::bodyVelocity(w.bodies[1]) - testing::bodyVelocity(w.bodies[0])).x() / 2.0;
  r.momentumError = (testing::linearMomentum(w) - p0).norm() / pScale;
  r.angularError = (testing::angularMomentum(w, about) - l0).norm() / (pScale * 0.05);
  return r;
}

TEST(PairRestitution, TwoBlocksPartSlowerAndKeepTheirMomentum) {
  // Measured rebound 0.914 with no damper (e = 1: the rest went into the blocks'
  // vibration), 0.224 asked 0.3 (0.672 before 2026-12-24, when the damper acted at the
  // world's origin, here block a's far corner). It overshoots e: its rate comes from the
  // patches' penalty springs alone, with the blocks' own compliance left out (docs/contact.md);
  // the causes were not separated. Asserted: it takes at least a fifth of the rebound
  // off, never adds, and the blocks still part (it never pulls harder than the contact
  // pushes), and it keeps momentum.
  const PairRun elastic = pairRun(1.0, 0.0);
  const PairRun damped = pairRun(0.3, 0.0);
  std::printf("pair rebound: e 1 %.4f, e 0.3 %.4f\n", elastic.rebound, damped.rebound);
  EXPECT_GT(elastic.rebound, 0.85);
  EXPECT_LT(elastic.rebound, 1.0 + 1e-3);
  EXPECT_LT(damped.rebound, 0.8 * elastic.rebound);
  EXPECT_GT(damped.rebound, 0);
  // +-q n at one point on the two sides: the sums cancel to the rounding of ~2000 steps
  // of node-force sums (1e-13 of the scale leaves a margin of ~100; measured 5e-15).
  for (const PairRun& r : {elastic, damped, pairRun(0.3, 0.01)}) {
    EXPECT_LT(r.momentumError, 1e-13);
    EXPECT_LT(r.angularError, 1e-13);
  }
}

// The damper acts at the patches' point wherever the pair is. A glancing pair (offset
// 12.3 mm, so that no block edges coincide) moved up to 10 m out parts as at the origin.
// Before 2026-12-24 the potential law without friction (every paper scene's fragment
// contact) left the patch weights at zero, so the damper's point was the world's origin:
// measured rebounds 0.648, 0.683 and 0.852 at 0, 0.5 and 10 m (0.852 with no damper at
// all), against 0.170142 at all four places now. Tolerance 1e-9: the moved runs differ
// only in the rounding of coordinates up to 200x larger. (With the blocks' edges
// exactly aligned, offset 0, the clip's rounding at coincident edges makes even the
// undamped rebound differ by up to 4.6% between places; not asserted.)
TEST(PairRestitution, TheDamperActsAtTheContactWhereverThePairIs) {
  const double offset = 0.0123;
  const PairRun here = pairRun(0.3, offset);
  std::printf("glancing pair rebound at the origin %.6f\n", here.rebound);
  EXPECT_LT(here.rebound, 0.8 * pairRun(1.0, offset).rebound);  // the damper acts
  for (const Vec3& shift : {Vec3(0.5, 0, 0), Vec3(10, 5, 0), Vec3(-3, 2, 1)})
    EXPECT_NEAR(pairRun(0.3, offset, shift).rebound, here.rebound, 1e-9) << shift.transpose();
}

}  // namespace
}  // namespace fracture::collide
