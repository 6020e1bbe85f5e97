// Rigid obstacles and projectiles (collide/rigid_contact.hpp, rigid_motion.hpp): a box's
// exact overlap force, a dynamic sphere's rebound and momentum balance, a scripted
// pendulum's path.
#include "collide/rigid_contact.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "collide/boundary.hpp"
#include "collide/overlap_volume.hpp"
#include "collide/sphere_tets.hpp"
#include "collide/contact_scenes.hpp"
#include "sim/fixed_region.hpp"
#include "sim/remesh.hpp"
#include "sim/state_archive.hpp"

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

// The restitution damper against rigid obstacles (restitution.hpp, wired in
// rigid_contact.cpp): the lead's ground test (restitution_test.cpp) on a box's top face.
namespace fracture::collide {
namespace {

// Sum over the block's bottom triangles of area^2 (m^4): the potential law's spring per
// unit k is sum a_e^2 over the elements whose base is sunk (force k V a, V = a d).
double bottomAreaSquares(const sim::TetMesh& m, double z) {
  double s = 0;
  for (const sim::Tet& t : m.elements)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<Vec3, 3> f;
      int k = 0;
      for (int i = 0; i < 4; ++i)
        if (i != skip) f[k++] = m.world[t[i]];
      const auto low = [z](const Vec3& x) { return std::abs(x.z() - z) < 1e-12; };
      if (low(f[0]) && low(f[1]) && low(f[2])) s += std::pow(0.5 * (f[1] - f[0]).cross(f[2] - f[0]).norm(), 2);
    }
  return s;
}

struct Rebound {
  double relative;  // the block's normal speed relative to the box after, over before
  Vec3 momentum0, momentum1, angular0, angular1;
  double scale;     // kg m/s: the momenta's size, for the conservation bound
  double lost;      // J: start energy + work injected - end energy (the dissipation)
  double relativeEnergy;  // J: the block's kinetic energy relative to the box before
  sim::TetMesh mesh;      // the block at the end
  RigidPose pose;         // the box at the end
};

// A 5 cm block falls flat at 1 m/s, without gravity, onto the top face of a box 100 times
// softer than the block (paper law k = E/L/100, N/m^3; potential law the same spring k A
// through k5 sum a_e^2), no other damping, no friction. The box is static, linear at
// `box_velocity`, or dynamic of mass `box_mass`.
Rebound boxRebound(double restitution, ContactLaw law, RigidMotion::Type type, const Vec3& box_velocity,
                   double box_mass = 0, int cells = 2, bool mesh = false) {
  sim::Material mat = test::testMaterial(1e6, 0.25, 1000);
  mat.psi = 0;
  sim::World w;
  w.gravity = Vec3::Zero();
  const double side = 0.05;
  const Vec3 fall(0, 0, -0.2);
  w.bodies.push_back(blockBody("b", cells, cells, cells, Vec3(side, side, side), mat, Vec3(0, 0, 1e-3), fall));
  RigidObstacleSettings s;
  s.name = "table";
  s.shape.type = RigidShape::Type::Box;
  s.shape.halfExtents = Vec3(0.2, 0.2, 0.05);
  if (mesh) {  // the same box as a triangle surface: node pressure k d A, spring k A
    s.shape.type = RigidShape::Type::Mesh;
    s.shape.surface = boxSurface(s.shape.halfExtents);
    s.shape.radius = s.shape.halfExtents.norm();
  }
  s.motion.type = type;
  s.motion.initial.position = Vec3(0.025, 0.025, -0.05);  // top face at z = 0
  s.motion.initial.velocity = box_velocity;
  s.motion.mass = box_mass;
  s.gravity = Vec3::Zero();
  s.law = law;
  s.damping = 0;
  const double k3 = (mat.lambda + 2 * mat.mu) / side / 100;  // N/m^3
  const bool perArea = law == ContactLaw::Paper || mesh;  // k in N/m^3
  s.stiffness = perArea ? k3 : k3 * side * side / bottomAreaSquares(w.bodies[0].mesh, 1e-3);
  s.restitution = restitution;
  w.externalForces.push_back(std::make_unique<RigidContact>(s));
  w.monitor.energyCheckInterval = 0;  // a moving box injects work: checked below instead
  w.initialize();
  const auto& box = static_cast<const RigidContact&>(*w.externalForces[0]);
  const Vec3 o(0.025, 0.025, 0);
  const auto momenta = [&](Vec3& p, Vec3& l) {
    p = testing::linearMomentum(w);
    l = testing::angularMomentum(w, o);
    if (box.dynamic()) {
      const RigidBodyState& r = box.state();
      p += r.mass * r.pose.velocity;
      l += (r.pose.position - o).cross(r.mass * r.pose.velocity) + r.spin;
    }
  };
  Rebound out;
  momenta(out.momentum0, out.angular0);
  const double before = (fall - box.pose().velocity).z();
  const double start = w.energies().total() + box.rigidEnergy();
  while (w.time < 0.2) w.step();
  momenta(out.momentum1, out.angular1);
  out.lost = start + box.injectedWork() - w.energies().total() - box.rigidEnergy();
  out.relativeEnergy = 0.5 * 0.125 * before * before;
  out.mesh = w.bodies[0].mesh;
  out.pose = box.pose();
  out.relative = (testing::bodyVelocity(w.bodies[0]) - box.pose().velocity).z() / -before;
  out.scale = out.momentum0.norm() + (box_mass + 0.125) * box_velocity.norm();
  return out;
}

TEST(RigidContact, ABlockOnAStaticBoxReboundsAtTheRestitutionAsked) {
  // As the ground's (restitution_test.cpp): the block's own vibration and the step keep
  // the rebound within a percent of the closed form: 0.01. Both laws: the potential law's
  // spring k a^2 per element, the paper law's k a.
  for (const ContactLaw law : {ContactLaw::Potential, ContactLaw::Paper})
    for (const double e : {1.0, 0.7, 0.3}) {
      const Rebound r = boxRebound(e, law, RigidMotion::Type::Static, Vec3::Zero());
      std::printf("static box, %s law, restitution %.2f: rebound %.4f\n", law == ContactLaw::Paper ? "paper" : "potential",
                  e, r.relative);
      EXPECT_NEAR(r.relative, e, 0.01) << "asked " << e;
    }
}

TEST(RigidContact, ABlockOnAStaticMeshReboundsAtTheRestitutionAsked) {
  // The node contacts (mesh, and sphere: nodeContact) with the same box as a triangle
  // surface. Measured 1.0000, 0.7010, 0.3008: the pressure k d A is linear in depth, as
  // the ground's; the same bound 0.01 (the block's vibration and the step).
  for (const double e : {1.0, 0.7, 0.3}) {
    const Rebound r = boxRebound(e, ContactLaw::Potential, RigidMotion::Type::Static, Vec3::Zero(), 0, 2, true);
    std::printf("static mesh, restitution %.2f: rebound %.4f\n", e, r.relative);
    EXPECT_NEAR(r.relative, e, 0.01) << "asked " << e;
  }
}

TEST(RigidContact, ABlockOnAMovingBoxReboundsAtTheRestitutionRelativeToIt) {
  // The box sinks at 0.1 m/s and slides at 0.06 m/s in x under the block falling at
  // 0.2 m/s: the approach is 0.1 m/s and the block leaves at -0.1 + 0.1 e. Measured
  // against the ground the ratio would be (1 - e) / 2, far from e: the damper sees the
  // speed relative to the surface. The box's path is fixed, so the energy is the
  // start's plus the work it injected (J.u included) less what was dissipated, and the
  // dissipation is frame-free: the block's relative kinetic energy times 1 - r^2 (r the
  // relative rebound), to the block's vibration (a percent of it, as the ground's: 0.01).
  for (const double e : {1.0, 0.7, 0.3}) {
    const Rebound r = boxRebound(e, ContactLaw::Potential, RigidMotion::Type::Linear, Vec3(0.06, 0, -0.1));
    std::printf("linear box, restitution %.2f: relative rebound %.4f, dissipated %.4f of the relative energy\n", e,
                r.relative, r.lost / r.relativeEnergy);
    EXPECT_NEAR(r.relative, e, 0.01) << "asked " << e;
    EXPECT_NEAR(r.lost / r.relativeEnergy, 1 - r.relative * r.relative, 0.01) << "asked " << e;
  }
}

TEST(RigidContact, ABlockOnADynamicBoxReboundsAtTheRestitutionAndConservesMomentum) {
  // A free box of the block's mass (0.125 kg) at rest: the pair's reduced mass is half
  // the block's, which the damper's w_n must include (with the block's alone it would
  // damp sqrt(2) too hard: zeta 1.34 x 1.41, e 0.23 for 0.3 asked). The reaction -J on the
  // box keeps the pair's momentum: symplectic Euler on both sides from the same forces,
  // exact to rounding (1e-9 relative, as the sphere's test above).
  for (const double e : {1.0, 0.3}) {
    const Rebound r = boxRebound(e, ContactLaw::Potential, RigidMotion::Type::Dynamic, Vec3::Zero(), 0.125);
    std::printf("dynamic box, restitution %.2f: relative rebound %.4f, momentum change %.3g, angular %.3g\n", e,
                r.relative, (r.momentum1 - r.momentum0).norm(), (r.angular1 - r.angular0).norm());
    EXPECT_NEAR(r.relative, e, 0.01) << "asked " << e;
    EXPECT_LT((r.momentum1 - r.momentum0).norm(), 1e-9 * r.scale);
    EXPECT_LT((r.angular1 - r.angular0).norm(), 1e-9 * r.scale * 0.05);
  }
}

TEST(RigidContact, RestitutionGivesTheSameBitsForOneAndTwoThreads) {
  // A 6 x 6 x 6 block (1296 elements: the elastic forces run in parallel chunks) on a
  // dynamic box with the damper on: the fragments' sums are gathered in a fixed order.
  auto run = [](int threads) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
    return boxRebound(0.3, ContactLaw::Potential, RigidMotion::Type::Dynamic, Vec3::Zero(), 0.125, 6);
  };
  const Rebound one = run(1), two = run(2);
  ASSERT_EQ(one.mesh.nodeCount(), two.mesh.nodeCount());
  EXPECT_LT(one.relative, 0.5);  // the damper acted (0.3 asked)
  EXPECT_EQ(0, std::memcmp(one.mesh.world.data(), two.mesh.world.data(), one.mesh.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(one.mesh.velocity.data(), two.mesh.velocity.data(), one.mesh.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(one.pose.position, two.pose.position);
  EXPECT_EQ(one.pose.velocity, two.pose.velocity);
}

// The node offsets (rigid_contact.hpp): a 4 x 4 x 1 slab of 0.25 m elements, the
// wall's size, under a sphere of the wall's ball's radius sunk between its nodes.
struct SlabUnderSphere {
  static constexpr double h = 0.25, k = 1e8;
  sim::Material material = test::testMaterial();
  std::vector<sim::Body> bodies;
  SlabUnderSphere() { bodies.push_back(blockBody("slab", 4, 4, 1, Vec3(4 * h, 4 * h, h), material, Vec3::Zero())); }
  sim::TetMesh& mesh() { return bodies[0].mesh; }
  // The top-face node at the slab's centre.
  int32_t centreNode() {
    for (std::size_t n = 0; n < mesh().nodeCount(); ++n)
      if ((mesh().world[n] - Vec3(2 * h, 2 * h, h)).norm() < 1e-12) return static_cast<int32_t>(n);
    return -1;
  }
  RigidObstacleSettings sphere(double radius, const Vec3& centre, double downSpeed = 0) const {
    RigidObstacleSettings s = sphereSettings(radius, downSpeed > 0 ? RigidMotion::Type::Linear : RigidMotion::Type::Static);
    s.motion.initial.position = centre;
    s.motion.initial.velocity = Vec3(0, 0, -downSpeed);
    s.stiffness = k;
    s.damping = 0;      // the pressure alone: energy and force are k d^2 A / 2 and k d A
    s.restitution = 1;  // no restitution damper
    return s;
  }
  // sum 1/2 k d^2 A_i over the boundary nodes inside the sphere: the plain node test's
  // energy (no offsets), from the boundary's area normals computed here.
  double plainEnergy(double radius, const Vec3& centre) {
    const MeshBoundary bd = meshBoundary(mesh());
    std::vector<Vec3> normal;
    nodeAreaNormals(mesh(), bd, normal);
    double e = 0;
    for (std::size_t i = 0; i < bd.nodes.size(); ++i) {
      const Vec3 offset = mesh().world[bd.nodes[i]] - centre;
      const double d = radius - offset.norm();
      if (d > 0) e += 0.5 * k * d * d * std::max(0.0, -offset.normalized().dot(normal[i]));
    }
    return e;
  }
  double pass(RigidContact& c, double time, sim::NodeForces* out = nullptr) {
    sim::NodeForces f(1, std::vector<Vec3>(mesh().nodeCount(), Vec3::Zero()));
    c.addForces(bodies, time, f);
    if (out) *out = f;
    return c.potentialEnergy(bodies);
  }
};

TEST(RigidContact, ANodeARemeshMakesInsideTheSphereAddsNoEnergy) {
  // The centre node split along a plane (normal (1, 0.5, 0)) that bisects top-face
  // edges: the sphere is put so that one such edge node is `depth` inside it, where it
  // has sunk between the edge's ends (they are 0.125 m to the side, outside it). Without the
  // offsets that node's 1/2 k d^2 A appears in one pass; with them it enters at rest and
  // is pushed by what the sphere moves on.
  SlabUnderSphere slab;
  const double r = 0.25, depth = 0.01, eps = 1e-3, speed = 1.0;
  const int32_t node = slab.centreNode();
  ASSERT_GE(node, 0);
  sim::TetMesh before = slab.mesh();
  const sim::NodeSplit split = sim::splitNode(slab.mesh(), slab.material, node, Vec3(1, 0.5, 0).normalized());
  ASSERT_TRUE(split.split) << split.reason;
  Vec3 made = Vec3::Constant(NAN);
  for (const int32_t n : split.newNodes) {
    const Vec3& x = slab.mesh().world[n];
    bool coincident = false;
    for (const Vec3& y : before.world) coincident = coincident || x == y;
    if (!coincident && std::abs(x.z() - SlabUnderSphere::h) < 1e-12) made = x;
  }
  ASSERT_TRUE(made.allFinite()) << "the split made no new node on the top face";
  const Vec3 centre = made + Vec3(0, 0, r - depth);
  std::swap(before, slab.mesh());  // the slab before the split
  ASSERT_EQ(slab.plainEnergy(r, centre), 0.0) << "an old node touches the sphere";

  RigidContact ball(slab.sphere(r, centre, speed));
  EXPECT_EQ(slab.pass(ball, 0), 0.0);
  sim::StateWriter checkpoint;  // taken between the pass and the remesh
  ball.saveState(checkpoint, slab.bodies);
  std::swap(before, slab.mesh());  // the remesh
  const double plain = slab.plainEnergy(r, centre);
  // The flaw the offsets mend: the plain node test would gain this in one pass
  // (1/2 k depth^2 A, A about a third of the faces around the node, ~0.03 m^2: ~150 J).
  ASSERT_GT(plain, 10.0);
  sim::NodeForces f;
  EXPECT_EQ(slab.pass(ball, 0, &f), 0.0);
  for (const Vec3& x : f[0]) EXPECT_EQ(x, Vec3::Zero());
  // Resumed from the checkpoint, the pass after the remesh sees the same entering nodes.
  RigidContact resumed(slab.sphere(r, centre, speed));
  sim::StateReader in(checkpoint.bytes(), "checkpoint");
  resumed.loadState(in, slab.bodies);
  EXPECT_EQ(slab.pass(resumed, 0), 0.0);
  // The sphere moves eps further in: the node is pushed by k eps A (it lies straight
  // under the centre, so its depth grows by eps exactly); the other nodes the split made
  // inside add their own (d - s)^2 A / 2 terms, (d - s) at most eps.
  const double t = eps / speed;
  const double pushed = slab.pass(ball, t, &f);
  const MeshBoundary bd = meshBoundary(slab.mesh());
  std::vector<Vec3> normal;
  nodeAreaNormals(slab.mesh(), bd, normal);
  // The edge node and its surface twin (the n- side's copy, also new) at `made`.
  double area = 0, madeForce = 0;
  for (std::size_t i = 0; i < bd.nodes.size(); ++i)
    if (slab.mesh().world[bd.nodes[i]] == made) {
      area += std::max(0.0, normal[i].dot(Vec3::UnitZ()));
      madeForce += f[0][bd.nodes[i]].z();
    }
  ASSERT_GT(area, 0);
  // 1e-12: d - s = eps is the difference of two depths r - |x - c| of about 1 cm, each
  // rounded to the ulp of |x - c| (0.24 m: 2.8e-17 m), so a few of those over eps = 1e-3 m,
  // about 1e-13 relative (measured: 8.9e-16).
  EXPECT_NEAR(-madeForce, SlabUnderSphere::k * eps * area, 1e-12 * SlabUnderSphere::k * eps * area);
  EXPECT_GE(pushed, 0.5 * SlabUnderSphere::k * eps * eps * area * (1 - 1e-12));
  EXPECT_LT(pushed, plain * 1e-2);  // (eps / depth)^2 = 1e-2 of the plain test's jump
  // Once the nodes leave the sphere their offsets are gone: back at the split's pose the
  // plain test's energy, to rounding.
  EXPECT_EQ(slab.pass(ball, -0.2 / speed), 0.0);
  EXPECT_NEAR(slab.pass(ball, 0), plain, 1e-12 * plain);
}

TEST(RigidContact, ASplitUnderTheSphereKeepsItsPressure) {
  // A small sphere pressing only the slab's centre node, which splits along x = 2h (no
  // edge crosses that plane: the split only divides the node's faces between n+ and
  // n-). n- is a copy at n+'s position and takes n+'s offset (none), so the pair keeps
  // the node's pressure: energy as before to rounding (A+ + A- = A: the crack faces are
  // edge-on to the sphere). An offset of its full depth on n- would halve it.
  SlabUnderSphere slab;
  const double r = 0.05, depth = 0.01;
  const int32_t node = slab.centreNode();
  ASSERT_GE(node, 0);
  const Vec3 centre = slab.mesh().world[node] + Vec3(0, 0, r - depth);
  RigidContact ball(slab.sphere(r, centre));
  const double before = slab.pass(ball, 0);
  ASSERT_GT(before, 0);
  EXPECT_NEAR(before, slab.plainEnergy(r, centre), 1e-12 * before);
  const sim::NodeSplit split = sim::splitNode(slab.mesh(), slab.material, node, Vec3::UnitX());
  ASSERT_TRUE(split.split) << split.reason;
  ASSERT_EQ(split.bisections, 0);
  ASSERT_EQ(slab.mesh().world[split.nodeMinus], slab.mesh().world[node]);
  const double after = slab.pass(ball, 0);
  EXPECT_NEAR(after, before, 1e-12 * before);
}


// The sphere by overlap volume (rigid_contact.hpp, SphereMethod::OverlapVolume).
RigidObstacleSettings byVolume(RigidObstacleSettings s) {
  s.sphereMethod = RigidObstacleSettings::SphereMethod::OverlapVolume;
  return s;
}

// A spherical cap's volume, depth d of a ball of radius r.
double capVolume(double r, double d) { return std::numbers::pi * d * d * (3 * r - d) / 3; }

// Each element's overlap with the sphere's polytope (sphere_tets.hpp) at `centre`, m^3.
std::vector<double> polytopeOverlaps(const sim::TetMesh& mesh, const Vec3& centre, double r) {
  std::vector<double> v(mesh.elementCount(), 0.0);
  for (std::size_t el = 0; el < mesh.elementCount(); ++el) {
    Tet x;
    for (int i = 0; i < 4; ++i) x[i] = mesh.world[mesh.elements[el][i]];
    for (const auto& c : sphereTets().corners) {
      Tet t;
      for (int i = 0; i < 4; ++i) t[i] = centre + r * c[i];
      v[el] += overlapVolume(x, t).volume;
    }
  }
  return v;
}
double polytopeOverlap(const sim::TetMesh& mesh, const Vec3& centre, double r) {
  double sum = 0;
  for (double v : polytopeOverlaps(mesh, centre, r)) sum += v;
  return sum;
}

TEST(RigidContact, ASphereByVolumeIsFeltBetweenNodes) {
  // The walls' ball 2 cm into the middle of a 0.25 m cell of the slab's top: no node is
  // inside it (the nearest are 0.177 m to the side, where the ball's surface is 3.2 cm
  // above the top), so the node test pushes nothing, and the overlap volume does.
  SlabUnderSphere slab;
  const double r = 0.25, depth = 0.02;
  const auto at = [&](double dz) { return Vec3(1.5 * slab.h, 1.5 * slab.h, slab.h + r - depth + dz); };
  RigidContact nodes(slab.sphere(r, at(0)));
  sim::NodeForces f;
  EXPECT_EQ(slab.pass(nodes, 0, &f), 0.0);
  for (const Vec3& x : f[0]) EXPECT_EQ(x, Vec3::Zero());
  const double k = 1e14;  // N/m^5
  auto volumeAt = [&](double dz, Vec3* total = nullptr) {
    RigidObstacleSettings s = byVolume(slab.sphere(r, at(dz)));
    s.stiffness = k;
    RigidContact ball(s);
    const double e = slab.pass(ball, 0, &f);
    if (total) {
      *total = Vec3::Zero();
      for (const Vec3& x : f[0]) *total += x;
      // The reaction on the ball is the negation (rounding of the sums).
      EXPECT_LT((ball.reactionForce() + *total).norm(), 1e-12 * total->norm());
    }
    return e;
  };
  Vec3 total;
  const double e = volumeAt(0, &total);
  // The elements' overlaps with the polytope placed as the contact places it: their sum
  // lies between the caps of the spheres the polytope lies between (0.9936 r and
  // 1.0115 r about the same centre: sphere_tets_test.cpp), and the energy is
  // sum k V_e^2 / 2 (rounding, 1e-12).
  double sumV = 0, sumSq = 0;
  for (double v : polytopeOverlaps(slab.mesh(), at(0), r)) sumV += v, sumSq += v * v;
  EXPECT_GT(sumV, capVolume(0.9936 * r, depth - 0.0064 * r));
  EXPECT_LT(sumV, capVolume(1.0115 * r, depth + 0.0115 * r));
  EXPECT_NEAR(e, 0.5 * k * sumSq, 1e-12 * e);
  // The force pushes the slab down, away from the ball, and it is the energy's gradient:
  // moving the ball up by dz is moving the slab down by dz, so F_z = dE/dz_ball (central
  // differences, 1 um; their error, dz^2 E'''/6, is far below 1e-6 of F).
  EXPECT_LT(total.z(), 0);
  EXPECT_LT(std::hypot(total.x(), total.y()), -1e-3 * total.z());
  const double dz = 1e-6;
  const double dEdz = (volumeAt(dz) - volumeAt(-dz)) / (2 * dz);
  EXPECT_NEAR(total.z(), dEdz, -1e-6 * total.z());
}


// A ball thrown at a free block's vertical edge, nothing damped (no gravity, psi 0, no
// contact damper, friction or restitution damper): the energy of block and ball at the
// end against the start, and its largest excursion, for both sphere methods.
struct EdgeHit {
  double endChange = 0, largest = 0, ballSpeed = 0;
  long long touching = 0;
};
EdgeHit edgeHit(RigidObstacleSettings::SphereMethod method, double step) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(blockBody("block", 2, 2, 2, Vec3(0.1, 0.1, 0.1), mat, Vec3::Zero()));
  RigidObstacleSettings s = sphereSettings(0.04, RigidMotion::Type::Dynamic);
  s.sphereMethod = method;
  s.motion.initial.position = Vec3(-0.041, 0.0, 0.05);  // at the edge x = y = 0
  s.motion.initial.velocity = Vec3(3, 0, 0);
  s.motion.mass = 2.0;
  s.damping = 0;
  s.restitution = 1;
  s.gravity = Vec3::Zero();
  w.externalForces.push_back(std::make_unique<RigidContact>(s));
  w.requestedStep = step;
  w.initialize();
  // The monitor's energy scale is the ball's 9 J (no gravity, the block at rest): before
  // it counted dynamic obstacles it was 1e-30 J, and a rise of 9 mJ stopped the run.
  EXPECT_NEAR(w.monitor.energyScale(), 0.5 * 2.0 * 9.0, 1e-12);
  const auto& ball = static_cast<const RigidContact&>(*w.externalForces[0]);
  const double e0 = w.energies().total();
  EdgeHit out;
  while (w.time < 0.06) {
    w.step();
    out.touching += ball.reactionForce().norm() > 0;
    out.largest = std::max(out.largest, std::abs(w.energies().total() - e0) / e0);
  }
  out.endChange = (w.energies().total() - e0) / e0;
  out.ballSpeed = ball.state().pose.velocity.norm();
  return out;
}

TEST(RigidContact, ASphereByVolumeHittingAnEdgeKeepsItsEnergy) {
  // Under the potential law the force is the energy's gradient, so symplectic Euler keeps
  // the energy to O(h): at the end it is back to 7.3e-7 of the start at h = 2e-5 s and
  // 1.9e-7 at 5e-6 s, the excursion during the contact 2.0e-4 and 5.1e-5 (measured).
  // Bounds: 1e-5 at the end (14 times the measured), and first order (a quarter, 0.3
  // allowed). The node test on the same hit (sphereMethod Nodes) ends 5.47% down at all
  // three of 2e-5, 1e-5 and 5e-6 s: its force is not a gradient, and that loss does not
  // shrink with the step.
  const EdgeHit coarse = edgeHit(RigidObstacleSettings::SphereMethod::OverlapVolume, 2e-5);
  const EdgeHit fine = edgeHit(RigidObstacleSettings::SphereMethod::OverlapVolume, 5e-6);
  ASSERT_GT(coarse.touching, 1000);  // 1,360 steps in contact
  EXPECT_GT(coarse.ballSpeed, 1.0);  // it bounced off and flies on (2.09 m/s)
  EXPECT_LT(std::abs(coarse.endChange), 1e-5);
  EXPECT_LT(std::abs(fine.endChange), 1e-5);
  EXPECT_LT(fine.largest, 0.3 * coarse.largest);
}

TEST(RigidContact, ASplitUnderASphereByVolumeAddsNoEnergy) {
  // The split of ANodeARemeshMakesInsideTheSphereAddsNoEnergy (its new top-face node 1 cm
  // inside the walls' ball), with the ball 3 cm into the slab over that node, so the
  // bisected elements overlap it: a split partitions each element, so the overlap's sum
  // stays (1e-12: rounding), and the energy sum k V_e^2 / 2 can only fall (the square of
  // a sum is at least the sum of the squares).
  SlabUnderSphere slab;
  const double r = 0.25, depth = 0.03;
  const int32_t node = slab.centreNode();
  ASSERT_GE(node, 0);
  const Vec3 centre = slab.mesh().world[node] + Vec3(0.0625, 0.03125, r - depth);
  RigidObstacleSettings s = byVolume(slab.sphere(r, centre));
  s.stiffness = 1e14;
  RigidContact ball(s);
  const double energyBefore = slab.pass(ball, 0), volumeBefore = polytopeOverlap(slab.mesh(), centre, r);
  ASSERT_GT(energyBefore, 0);
  const sim::NodeSplit split = sim::splitNode(slab.mesh(), slab.material, node, Vec3(1, 0.5, 0).normalized());
  ASSERT_TRUE(split.split) << split.reason;
  ASSERT_GT(split.bisections, 0);
  const double energyAfter = slab.pass(ball, 0), volumeAfter = polytopeOverlap(slab.mesh(), centre, r);
  EXPECT_NEAR(volumeAfter, volumeBefore, 1e-12 * volumeBefore);
  EXPECT_LE(energyAfter, energyBefore * (1 + 1e-12));
}


TEST(RigidContact, ASphereByVolumeUnderThePaperLawPushesWithKV) {
  // The paper's law, f = k V along the area normal of the overlap's faces on the two
  // surfaces (contact.law: paper): the same 2 cm press, each element pushed by k V_e
  // along a unit normal, so the sum is at most k sum V_e (rounding), and nearly all of it
  // along -z: the cap's rim tilts by up to asin(0.1 / 0.25) = 24 degrees, but the rim's
  // elements hold little of V (a mean cosine over 0.95 asked).
  SlabUnderSphere slab;
  const double r = 0.25, depth = 0.02, k = 1e8;
  const Vec3 centre(1.5 * slab.h, 1.5 * slab.h, slab.h + r - depth);
  RigidObstacleSettings s = byVolume(slab.sphere(r, centre));
  s.law = ContactLaw::Paper;
  RigidContact ball(s);
  sim::NodeForces f;
  slab.pass(ball, 0, &f);
  double expected = 0;
  for (double v : polytopeOverlaps(slab.mesh(), centre, r)) expected += k * v;
  Vec3 total = Vec3::Zero();
  for (const Vec3& x : f[0]) total += x;
  ASSERT_GT(expected, 0);
  EXPECT_LT(total.norm(), expected * (1 + 1e-12));  // a sum of k V_e along unit normals
  EXPECT_GT(-total.z(), 0.95 * expected);            // normals within 18 degrees of -z
}

TEST(RigidContact, EveryNodeItPushesIsInReach) {
  // A ball (by node test and by overlap volume) sunk 5 cm into a block's top, and a
  // box pressed into its side: each obstacle marks in reach (markNodesInReach) every node
  // it pushes, and leaves the block's far side unmarked (the in-reach step bound counts
  // its rows only at the marks).
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  for (const auto method : {RigidObstacleSettings::SphereMethod::Nodes, RigidObstacleSettings::SphereMethod::OverlapVolume}) {
    std::vector<sim::Body> bodies;
    bodies.push_back(blockBody("block", 4, 4, 4, Vec3(0.4, 0.4, 0.4), mat, Vec3::Zero()));
    RigidObstacleSettings ball = sphereSettings(0.15, RigidMotion::Type::Static);
    ball.sphereMethod = method;
    ball.motion.initial.position = Vec3(0.2, 0.2, 0.5);
    RigidObstacleSettings box;
    box.name = "box";
    box.shape.type = RigidShape::Type::Box;
    box.shape.halfExtents = Vec3(0.05, 0.1, 0.1);
    box.motion.type = RigidMotion::Type::Static;
    box.motion.initial.position = Vec3(-0.04, 0.2, 0.2);
    for (const RigidObstacleSettings& s : {ball, box}) {
      RigidContact contact(s);
      sim::NodeForces f(1, std::vector<Vec3>(bodies[0].mesh.nodeCount(), Vec3::Zero()));
      contact.addForces(bodies, 0.0, f);
      std::vector<std::uint8_t> mark(bodies[0].mesh.nodeCount(), 0);
      ASSERT_TRUE(contact.markNodesInReach(bodies, 0, 1e-3, mark));
      int pushed = 0, marked = 0, far = 0;
      for (std::size_t n = 0; n < mark.size(); ++n) {
        marked += mark[n];
        if (f[0][n].squaredNorm() > 0) {
          ++pushed;
          EXPECT_TRUE(mark[n]) << s.name << ": node " << n << " pushed, not in reach";
        }
        const Vec3& x = bodies[0].mesh.world[n];
        if (mark[n] && x.z() < 0.1 && x.x() > 0.3) ++far;  // the corner away from both
      }
      EXPECT_GE(pushed, 5) << s.name;  // the node test: the five top nodes within 0.15 m
      EXPECT_EQ(far, 0) << s.name;
      EXPECT_LT(marked, int(mark.size()) / 2) << s.name;
    }
  }
}

}  // namespace
}  // namespace fracture::collide
