// The ground's dampers' caps take the step being taken (sim::ExternalForce::beginStep):
// one step of the damper removes at most half the velocity it damps, over that step. A
// step shorter than an earlier one (one that lands on a frame time, or the in-reach step
// falling as a contact comes near) gets its own, looser cap; with the largest step so far
// it would be held to the earlier step's.
#include <gtest/gtest.h>

#include <cstring>
#include <span>
#include <vector>

#include "collide/contact_scenes.hpp"
#include "collide/ground_contact.hpp"
#include "support/small_tasks.hpp"  // every test of test_collide at small task grains

namespace fracture::collide {
namespace {

using sim::Vec3;
using testing::blockBody;

// The ground's damping force on a 6 x 4 x 4 cm block pressed 1 mm into a ground 1e6
// times stiffer than the automatic one (so the damper's cap binds), moving along z at
// `speed`, after a step of 1e-5 s and then `step` began: the z force with the damper
// (`restitution` < 1 or `damping` > 0) less the same without it (the elastic part).
struct DamperForce {
  double force = 0;  // N, along z
  double mass = 0;   // kg
};
DamperForce damperForce(double speed, double step, double restitution, double damping) {
  sim::Body b = blockBody("b", 3, 2, 2, Vec3(0.06, 0.04, 0.04), test::testMaterial(), Vec3(0, 0, -1e-3),
                          Vec3(0, 0, speed));
  auto zForce = [&](double r, double d) {
    GroundSettings g;
    g.stiffness = 1e6 * (b.material.lambda + 2 * b.material.mu) / 0.02;  // N/m^3
    g.restitution = r;
    g.damping = d;
    GroundContact ground(g);
    std::vector<sim::Body> bodies;
    bodies.push_back(b);
    sim::NodeForces f(1, std::vector<Vec3>(b.mesh.nodeCount(), Vec3::Zero()));
    ground.beginStep(1e-5);
    ground.beginStep(step);
    ground.addForces(std::span<const sim::Body>(bodies), 0, f);
    double z = 0;
    for (const Vec3& x : f[0]) z += x.z();
    return z;
  };
  return {zForce(restitution, damping) - zForce(1, 0), b.mesh.totalMass()};
}

TEST(DamperCap, TheRestitutionDamperTakesHalfTheSpeedOverTheStepBeingTaken) {
  // Leaving the ground at 0.5 m/s: the damper on the fragment's rigid motion pulls back,
  // its cap 0.5 / (h w_n) binding (the ground is stiff), so one step takes off half the
  // speed over whichever step it is told, the shorter one after the longer included.
  const DamperForce full = damperForce(0.5, 1e-5, 0.3, 0);
  const DamperForce tenth = damperForce(0.5, 1e-6, 0.3, 0);
  ASSERT_LT(full.force, 0) << "it opposes the leaving";
  // Half the centre's speed (the block moves without turning, w_n = 1 / M), to the
  // rounding of the node sums less the elastic part (1e-12 of it here).
  EXPECT_NEAR(1e-5 * -full.force / full.mass, 0.25, 1e-9);
  EXPECT_NEAR(1e-6 * -tenth.force / tenth.mass, 0.25, 1e-9);
}

TEST(DamperCap, TheContactLawsDamperIsCappedOverTheStepBeingTaken) {
  // Pressing in at 0.5 m/s with damping 5e6 times the impedance (every patch's cap
  // binds): the potential law's c Vdot, capped patch by patch at 0.5 / (h sum_i
  // |dV/dx_i|^2 / m_i), is then 1 / h: ten times the force over a tenth of the step,
  // though the longer step came first (with the largest step so far it would be the same).
  const DamperForce full = damperForce(-0.5, 1e-5, 1, 5e6);
  const DamperForce tenth = damperForce(-0.5, 1e-6, 1, 5e6);
  ASSERT_GT(full.force, 0) << "it opposes the pressing";
  EXPECT_NEAR(tenth.force / full.force, 10, 1e-9);
  // The cap is per patch, and the bottom nodes are shared by several elements' patches:
  // the block's centre loses more than half its speed in the step (0.883 measured),
  // but less than all of it, so the step does not reverse it.
  const double taken = 1e-5 * full.force / full.mass / 0.5;
  std::printf("law's damper at its cap: one step takes %.4f of the block's speed\n", taken);
  EXPECT_GT(taken, 0.5);
  EXPECT_LT(taken, 1);
  // At the default damping (0.5 of the impedance) the cap is far from binding: the
  // force is the impedance's, the same over either step.
  const DamperForce usual = damperForce(-0.5, 1e-5, 1, 0.5);
  const DamperForce usualTenth = damperForce(-0.5, 1e-6, 1, 0.5);
  const double usualTaken = 1e-5 * usual.force / usual.mass / 0.5;
  std::printf("law's damper at the default damping: one step of 1e-5 s takes %.3g of the block's speed\n", usualTaken);
  EXPECT_LT(usualTaken, 0.01);
  EXPECT_NEAR(usualTenth.force / usual.force, 1, 1e-9);
}

// The ground's chunks are the task grain's (sim/task_grain.hpp): its pushes are gathered
// in element order whatever the chunks, so the forces are the same bits at any grain. A
// tilted block of 1,152 elements, sliding and pressed in (friction, its shared cap and
// the restitution damper all act), at 8, 256 and the default 2,048 elements a chunk.
TEST(GroundContact, TheChunksChangeNoBitOfTheForces) {
  EXPECT_NE(test::kSmallTasks, nullptr);
  EXPECT_EQ(sim::taskGrain().elements, 256u);  // the binary's environment took
  const Eigen::Matrix3d tilt = Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized()).toRotationMatrix();
  sim::Body b = blockBody("b", 8, 6, 4, Vec3(0.16, 0.12, 0.08), test::testMaterial(), Vec3(0, 0, -4e-3),
                          Vec3(0.3, -0.2, -0.4), tilt);
  auto forces = [&](std::size_t chunk) {
    test::GrainScope scope({chunk, sim::taskGrain().nodes});
    GroundSettings g;
    g.friction = 0.5;
    g.restitution = 0.3;
    GroundContact ground(g);
    std::vector<sim::Body> bodies{b};
    sim::NodeForces f(1, std::vector<Vec3>(b.mesh.nodeCount(), Vec3::Zero()));
    ground.beginStep(1e-5);
    ground.addForces(std::span<const sim::Body>(bodies), 0, f);
    return f[0];
  };
  const std::vector<Vec3> tiny = forces(8), small = forces(256), standard = forces(sim::TaskGrain{}.elements);
  double largest = 0;
  for (const Vec3& x : tiny) largest = std::max(largest, x.norm());
  ASSERT_GT(largest, 0) << "the block touches the ground";
  EXPECT_EQ(0, std::memcmp(tiny.data(), small.data(), tiny.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(tiny.data(), standard.data(), tiny.size() * sizeof(Vec3)));
}

}  // namespace
}  // namespace fracture::collide
