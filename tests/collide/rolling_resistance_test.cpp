// The rolling resistance (collide/rolling_resistance.hpp): its node forces as a rigid
// couple against the rolling, its cap, nothing for a piece at rest, sliding or spinning
// about the normal, and the deceleration it gives a cylinder rolling on the ground.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "collide/contact_scenes.hpp"
#include "collide/ground_contact.hpp"
#include "collide/rolling_resistance.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;
using testing::blockBody;

// A 3x2x2 block moving and turning about its centre (0.03, 0.02, 0.02).
sim::Body movingBlock(const Vec3& velocity, const Vec3& spin) {
  sim::Body b = blockBody("b", 3, 2, 2, Vec3(0.06, 0.04, 0.04), test::testMaterial(), Vec3(0, 0, 0));
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n)
    b.mesh.velocity[n] = velocity + spin.cross(b.mesh.world[n] - Vec3(0.03, 0.02, 0.02));
  return b;
}

struct Sums {
  double mass = 0;
  Vec3 centre = Vec3::Zero(), net = Vec3::Zero(), moment = Vec3::Zero();
  double power = 0, scale = 0;
};
Sums sums(const sim::TetMesh& m, const std::vector<Vec3>& f) {
  Sums s;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    s.mass += m.mass[n];
    s.centre += m.mass[n] * m.world[n];
  }
  s.centre /= s.mass;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    s.net += f[n];
    s.moment += (m.world[n] - s.centre).cross(f[n]);
    s.power += f[n].dot(m.velocity[n]);
    s.scale += f[n].norm();
  }
  return s;
}

// One patch gathered and the couple applied, as GroundContact does it.
int applyOnePatch(const RollingResistance& r, const sim::Body& b, int32_t node, const Vec3& normal_force,
                  const Vec3& point, double step, std::vector<Vec3>& f) {
  FragmentContacts contacts;
  contacts.begin(b);
  contacts.add(node, normal_force, point);
  return r.apply(b, contacts, contacts.motions(b.mesh), step, f);
}

TEST(RollingResistance, NodeForcesAreARigidCoupleAgainstTheRolling) {
  // Spinning about (1, -2, 0.5) and moving, pressed up by 5 N at a point of its base.
  const Vec3 spin(1, -2, 0.5);
  sim::Body b = movingBlock(Vec3(0.3, -0.1, 0.0), spin);
  const sim::TetMesh& m = b.mesh;
  const double mu = 0.05, push = 5.0;
  const RollingResistance r(mu);
  const Vec3 point(0.031, 0.018, 0);
  std::vector<Vec3> f(m.nodeCount(), Vec3::Zero());
  ASSERT_EQ(applyOnePatch(r, b, 0, Vec3(0, 0, push), point, 1e-6, f), 1);
  const Sums s = sums(m, f);
  // The couple -tau u, u the rolling part of the spin (no z part), tau = mu |F| R_eff with
  // R_eff the centre's height 0.02 m (the cap 0.5 |w_t| / (h u.I^-1 u) is ~1e4 larger at
  // h = 1e-6). Zero net force and that moment, to the rounding of a sum over 72 nodes.
  const Vec3 u = Vec3(spin.x(), spin.y(), 0).normalized();
  const double tau = mu * push * 0.02;
  EXPECT_LT(s.net.norm(), 1e-14 * s.scale);
  EXPECT_LT((s.moment + tau * u).norm(), 1e-12 * tau);
  // It only dissipates: its power is T.w = -tau |w_t|.
  EXPECT_LT(s.power, 0);
  EXPECT_NEAR(s.power, -tau * std::hypot(spin.x(), spin.y()), 1e-12 * tau);
  // Every node gets the same rigid acceleration field alpha x (x - c): differences of
  // accelerations are perpendicular to the nodes' offsets.
  const Vec3 a0 = f[0] / m.mass[0];
  for (std::size_t n = 1; n < m.nodeCount(); ++n) {
    const Vec3 a = f[n] / m.mass[n];
    EXPECT_LT(std::abs((a - a0).dot(m.world[n] - m.world[0])), 1e-12 * a.norm() * 0.1) << "node " << n;
  }
}

// The fragment's angular velocity from its nodes (lumped masses), as fragmentMotions has it.
Vec3 angularVelocity(const sim::TetMesh& m) {
  const std::vector<int32_t> one(m.nodeCount(), 0);
  return fragmentMotions(m, one, {1})[0].angularVelocity;
}

TEST(RollingResistance, OneStepNeverReversesTheRolling) {
  // A push so large that the cap binds: one step of the couple alone (v += h f / m) takes
  // exactly half of the rolling part off, and leaves the spin about the normal as it was
  // up to the inertia's coupling (u.I^-1 z is not zero for a box turned off its axes, so
  // only the rolling part is asserted).
  const Vec3 spin(1, -2, 0.5);
  sim::Body b = movingBlock(Vec3::Zero(), spin);
  sim::TetMesh& m = b.mesh;
  const double h = 1e-3;
  const RollingResistance r(1.0);
  std::vector<Vec3> f(m.nodeCount(), Vec3::Zero());
  ASSERT_EQ(applyOnePatch(r, b, 3, Vec3(0, 0, 1e6), Vec3(0.03, 0.02, 0), h, f), 1);
  const Vec3 before = angularVelocity(m);
  const Vec3 u = Vec3(before.x(), before.y(), 0).normalized();
  for (std::size_t n = 0; n < m.nodeCount(); ++n) m.velocity[n] += h * f[n] / m.mass[n];
  const Vec3 after = angularVelocity(m);
  EXPECT_NEAR(after.dot(u), 0.5 * before.dot(u), 1e-12);
  EXPECT_GT(after.dot(u), 0);
}

TEST(RollingResistance, NothingForAPieceAtRestSlidingOrSpinningAboutTheNormalOrPinned) {
  struct Case {
    const char* what;
    Vec3 velocity, spin;
    bool pinned;
  };
  for (const Case& c : {Case{"at rest", Vec3::Zero(), Vec3::Zero(), false},
                        Case{"sliding", Vec3(0.5, -0.2, 0), Vec3::Zero(), false},
                        Case{"spinning about the normal", Vec3(0.5, 0, 0), Vec3(0, 0, 3), false},
                        Case{"pinned", Vec3::Zero(), Vec3(0, 2, 0), true}}) {
    sim::Body b = movingBlock(c.velocity, c.spin);
    if (c.pinned) b.mesh.fixed[5] = 1;  // no rigid motion to resist
    const RollingResistance r(0.5);
    std::vector<Vec3> f(b.mesh.nodeCount(), Vec3::Zero());
    const int count = applyOnePatch(r, b, 0, Vec3(0, 0, 5.0), Vec3(0.03, 0.02, 0), 1e-5, f);
    if (c.velocity.norm() > 0 && !c.pinned) {
      // Sliding or spinning about n: w from the nodes' angular momentum carries a rolling
      // part of rounding size (1e-16 of the motion's scale), and the cap
      // 0.5 |w_t| / (h u.I^-1 u) keeps its couple as small: node forces ~1e-14 N, against
      // ~1e-2 N for a roll at 1 rad/s under this push (the first test's).
      for (const Vec3& x : f) EXPECT_LT(x.norm(), 1e-12) << c.what;
      continue;
    }
    EXPECT_EQ(count, 0) << c.what;
    for (const Vec3& x : f) EXPECT_EQ(x, Vec3::Zero()) << c.what;
  }
  EXPECT_FALSE(RollingResistance(0).active());
  EXPECT_EQ(rollingTorque(0.1, 5, -0.01, 1, 1, 1e-5), 0);
  EXPECT_EQ(rollingTorque(0.1, 5, 0.01, 0, 1, 1e-5), 0);  // centre below the contact: no lever
}

// GroundContact gathers a body's contacts once per pass and computes its fragments' rigid
// motions once for both the restitution damper and the rolling resistance (the apply
// overloads that take a FragmentContacts and its motions). Against each with its own
// gather and motions, as the ground ran them before: the same node forces, bit for bit,
// on a body of two fragments, one leaving the ground while rolling (the damper and the
// couple both act) and one pressed onto it while rolling (the couple alone).
TEST(RollingResistance, ASharedGatherGivesTheBitsOfSeparateOnes) {
  sim::Body b = movingBlock(Vec3(0.3, -0.1, 0.4), Vec3(1, -2, 0.5));
  sim::Body other = movingBlock(Vec3(-0.2, 0, -0.3), Vec3(0, 3, 0.2));
  for (Vec3& x : other.mesh.material) x.x() += 0.2;  // beside it: a rigid field still
  const int32_t offset = testing::appendMesh(b.mesh, other.mesh);
  b.mesh.initialize(b.material);
  const sim::TetMesh& m = b.mesh;
  struct Patch {
    int32_t node;
    Vec3 force, point;
    double section;
  };
  const std::vector<Patch> patches{{0, Vec3(0, 0, 3.0), Vec3(0.01, 0.01, 0), 2e-4},
                                   {5, Vec3(0.1, 0, 2.0), Vec3(0.05, 0.03, 0), 1e-4},
                                   {offset, Vec3(0, 0, 4.0), Vec3(0.22, 0.02, 0), 3e-4}};
  const double k = 1e9, h = 1e-5, mu = 0.1;
  std::vector<Vec3> separate(m.nodeCount(), Vec3::Zero()), shared = separate;
  Restitution damper(0.3);
  const RollingResistance rolling(mu);
  FragmentContacts own;  // the couple's own gather and motions, taken after the damper's apply
  damper.begin(b);
  own.begin(b);
  for (const Patch& p : patches) {
    damper.add(p.node, p.force, p.point, p.section);
    own.add(p.node, p.force, p.point);
  }
  const int damped = damper.apply(b, k, h, separate);
  const int turned = rolling.apply(b, own, own.motions(m), h, separate);
  EXPECT_EQ(damped, 1);  // the first fragment leaves the ground, the second approaches it
  EXPECT_EQ(turned, 2);

  FragmentContacts contacts;
  contacts.begin(b);
  for (const Patch& p : patches) contacts.add(p.node, p.force, p.point, p.section);
  const std::vector<FragmentMotion> motion = contacts.motions(m);
  ASSERT_EQ(motion.size(), 2u);
  EXPECT_EQ(damper.apply(b, contacts, motion, k, h, shared), damped);
  EXPECT_EQ(rolling.apply(b, contacts, motion, h, shared), turned);
  ASSERT_EQ(std::memcmp(separate.data(), shared.data(), separate.size() * sizeof(Vec3)), 0);
  double largest = 0;
  for (const Vec3& f : shared) largest = std::max(largest, f.norm());
  EXPECT_GT(largest, 0);
}

// A solid cylinder of radius R along y: a 10 x 2 x 10 box mesh whose x-z square is mapped
// onto the disk (x, z) -> R (x sqrt(1 - z^2 / 2), z sqrt(1 - x^2 / 2)), its lowest point on
// the ground, rolling along +x at `speed` without slip.
constexpr double kRadius = 0.05;
sim::Body rollingCylinder(const sim::Material& mat, double speed) {
  sim::Body b = blockBody("cylinder", 10, 2, 10, Vec3(2, 0.06, 2), mat, Vec3(-1, 0, -1));
  sim::TetMesh& m = b.mesh;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const double x = m.material[n].x(), z = m.material[n].z();
    m.material[n] = Vec3(kRadius * x * std::sqrt(1 - z * z / 2), m.material[n].y(),
                         kRadius * (1 + z * std::sqrt(1 - x * x / 2)));
    m.world[n] = m.material[n];
  }
  m.initialize(mat);
  const Vec3 centre = testing::centreOfMass(b), spin(0, speed / kRadius, 0);
  for (std::size_t n = 0; n < m.nodeCount(); ++n) m.velocity[n] = Vec3(speed, 0, 0) + spin.cross(m.world[n] - centre);
  return b;
}

struct Roll {
  double deceleration = 0;  // m/s^2, the centre's, fitted over [0.05, 0.25] s
  double predicted = 0;     // mu_r g R^2 / (I / M + R^2), I the mesh's lumped inertia
  sim::TetMesh mesh;
};

Roll roll(double mu_r, double until = 0.25) {
  sim::Material mat = test::testMaterial(2e6, 0.25, 1000);  // stiff enough to roll as a rigid body
  sim::World w;
  w.bodies.push_back(rollingCylinder(mat, 0.5));
  GroundSettings g;
  g.friction = 0.8;  // far above the 2/3 mu_r needed to keep it from slipping
  g.stiffness = 1e8;  // N/m^3: it sinks ~0.15 mm, the depth of the rim polygon's sagitta
  g.rollingResistance = mu_r;
  w.externalForces.push_back(std::make_unique<GroundContact>(g));
  w.initialize();
  // Least-squares slope of the centre's x velocity against time.
  double st = 0, sv = 0, stt = 0, stv = 0;
  int samples = 0;
  while (w.time < until) {
    w.step();
    if (w.time < 0.05) continue;
    const double v = testing::bodyVelocity(w.bodies[0]).x();
    st += w.time;
    sv += v;
    stt += w.time * w.time;
    stv += w.time * v;
    ++samples;
  }
  Roll r;
  r.deceleration = -(samples * stv - st * sv) / (samples * stt - st * st);
  const sim::TetMesh& m = w.bodies[0].mesh;
  const Vec3 c = testing::centreOfMass(w.bodies[0]);
  double mass = 0, inertia = 0;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const Vec3 x = m.world[n] - c;
    mass += m.mass[n];
    inertia += m.mass[n] * (x.x() * x.x() + x.z() * x.z());
  }
  r.predicted = mu_r * w.gravity.norm() * c.z() * c.z() / (inertia / mass + c.z() * c.z());
  r.mesh = m;
  return r;
}

TEST(RollingResistance, ACylinderRollingOnTheGroundDeceleratesAtTheLawsRate) {
  // Rolling without slip, the couple tau = mu_r M g R_eff about the contact meets the
  // inertia I + M R^2 there: a = mu_r g R R_eff / (I / M + R^2) = (2/3) mu_r g for a solid
  // cylinder (R_eff = R, its centre's height). The mesh's rim is a 40-sided polygon, which
  // itself slows the roll a little (its corners strike the ground; the ground's damper and
  // restitution take that): measured with mu_r = 0 and subtracted. On the ground's
  // automatic stiffness (far stiffer: it sinks in far less than the polygon's 0.15 mm
  // sagitta) the corners make it hop, its normal force swinging from 3.6 to 16 N about its
  // 4.6 N weight, and the added deceleration came out 33% above the law (at E = 2e7); on
  // this softer ground (k = 1e8 N/m^3, sink-in ~ the sagitta) measured 0.6747 against
  // 0.6473 (+4.2%); with E = 5e6 +3.4%, 1e6 +5.0%; with E = 5e6 on k = 1e7 (sink-in ~5
  // sagittas) -3.2%. Tolerance 8%: above that +-5% spread over the piece's and the ground's
  // stiffness, below mu_r's own 10% steps (0.1 against 0.11).
  const Roll free = roll(0), resisted = roll(0.1);
  const double added = resisted.deceleration - free.deceleration;
  std::printf("cylinder: deceleration %.4f m/s^2 without, %.4f with mu_r 0.1: %.4f added, law %.4f "
              "((2/3) mu_r g = %.4f)\n",
              free.deceleration, resisted.deceleration, added, resisted.predicted, 2.0 / 3 * 0.1 * 9.81);
  EXPECT_NEAR(added, resisted.predicted, 0.08 * resisted.predicted);
}

TEST(RollingResistance, SameBitsForOneAndTwoThreads) {
  // The cylinder's 1200 elements: the ground's elements run in parallel chunks, and the
  // fragments' sums are gathered in element order.
  auto run = [](int threads) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
    return roll(0.1, 0.06).mesh;
  };
  const sim::TetMesh one = run(1), two = run(2);
  ASSERT_EQ(one.nodeCount(), two.nodeCount());
  EXPECT_EQ(0, std::memcmp(one.world.data(), two.world.data(), one.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(one.velocity.data(), two.velocity.data(), one.nodeCount() * sizeof(Vec3)));
}

}  // namespace
}  // namespace fracture::collide
