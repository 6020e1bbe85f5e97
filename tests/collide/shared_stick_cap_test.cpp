// The friction's shared stick cap (collide/shared_stick_cap.hpp): after it no slip mode
// of h M^-1 C loses more than half its speed in a step, however many patches share a
// node; a patch whose nodes are not overloaded is left as it was.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>
#include <span>
#include <vector>

#include "collide/contact_scenes.hpp"
#include "collide/ground_contact.hpp"
#include "collide/shared_stick_cap.hpp"
#include "collide/tet_contact.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;

// The largest eigenvalue of h M^-1 C, C = sum_p s_p gamma_p w_p w_p^T (the scalar part:
// the tangential projections have norm 1), through the similar M^-1/2 C M^-1/2.
double largestRate(const std::vector<StickPatch>& patches, const std::vector<double>& scale,
                   const std::vector<double>& inverseMass, double step) {
  const auto n = static_cast<Eigen::Index>(inverseMass.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const StickPatch& s = patches[p];
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < s.count; ++i)
      u[static_cast<Eigen::Index>(s.node[i])] += s.weight[i] * std::sqrt(inverseMass[s.node[i]]);
    a += (step * scale[p] * s.gain) * u * u.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff();
}

TEST(SharedStickCap, NoSlipModeLosesMoreThanHalfItsSpeedInAStep) {
  // 40 nodes of random masses, 60 patches of 4 or 8 random nodes (so nodes are shared
  // by about 9 patches), random barycentric weights, each gamma at its own per-patch cap
  // 0.5 / (h sum w^2 / m): the cap friction.cpp gives alone.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double h = 1e-5;
  std::vector<double> inverseMass(40);
  for (double& w : inverseMass) w = 1.0 / (1e-4 + 1e-3 * uniform(rng));  // 0.1 to 1.1 g
  std::vector<StickPatch> patches(60);
  for (std::size_t p = 0; p < patches.size(); ++p) {
    StickPatch& s = patches[p];
    s.count = p % 2 ? 8 : 4;
    for (int side = 0; side < s.count / 4; ++side) {
      double sum = 0;
      for (int i = 0; i < 4; ++i) sum += s.weight[4 * side + i] = 0.05 + uniform(rng);
      for (int i = 0; i < 4; ++i) s.weight[4 * side + i] *= (side ? -1.0 : 1.0) / sum;
    }
    double inertia = 0;  // sum w^2 / m
    for (int i = 0; i < s.count; ++i) {
      s.node[i] = std::uniform_int_distribution<std::size_t>(0, inverseMass.size() - 1)(rng);
      s.inverseMass[i] = inverseMass[s.node[i]];
      inertia += s.weight[i] * s.weight[i] * s.inverseMass[i];
    }
    s.gain = 0.5 / (h * inertia);
  }
  const std::vector<double> ones(patches.size(), 1.0);
  const double before = largestRate(patches, ones, inverseMass, h);
  std::printf("per-patch caps only: largest h M^-1 C eigenvalue %.3f\n", before);
  ASSERT_GT(before, 2) << "the setup must overload the nodes: rates over 2 are unstable";

  SharedStickCap cap;
  cap.begin(inverseMass.size(), h);
  for (const StickPatch& s : patches) cap.add(s);
  std::vector<double> scale;
  for (const StickPatch& s : patches) scale.push_back(cap.scale(s));
  const double after = largestRate(patches, scale, inverseMass, h);
  std::printf("shared cap: largest eigenvalue %.3f\n", after);
  // Gershgorin's bound, to the rounding of a 40 x 40 eigensolve.
  EXPECT_LE(after, 0.5 * (1 + 1e-12));
  // Gershgorin is conservative, but not by more than the patches' sharing: the scaled
  // rate stays above a tenth of the bound (0.5 / 10), or friction would be needlessly weak.
  EXPECT_GT(after, 0.05);
}

TEST(SharedStickCap, APatchAloneIsLeftAsItWas) {
  // One patch of four equal-mass nodes at equal weights at its own cap: its Gershgorin
  // row sums are exactly the per-patch cap's 0.5, so the scale is 1 and the forces are
  // the same bits.
  StickPatch s;
  s.count = 4;
  for (int i = 0; i < 4; ++i) {
    s.node[i] = static_cast<std::size_t>(i);
    s.weight[i] = 0.25;
    s.inverseMass[i] = 1e3;
  }
  const double h = 1e-5;
  s.gain = 0.5 / (h * 4 * 0.0625 * 1e3);
  SharedStickCap cap;
  cap.begin(4, h);
  cap.add(s);
  EXPECT_EQ(cap.scale(s), 1.0);
  std::array<Vec3, 8> force;
  force.fill(Vec3(1, 2, 3));
  const std::array<Vec3, 8> before = force;
  SharedStickCap::apply(cap.scale(s), s, Vec3(-4, 5, 0), force);
  EXPECT_EQ(force, before);
}

TEST(SharedStickCap, ABlockSlippingOnTheFloorKeepsAtLeastHalfItsSlipAtEveryNode) {
  // A 6 x 4 x 4 cm block, 3 x 2 x 2 cubes of six tets, pressed 1 mm into a floor 100 times
  // stiffer than the automatic one with friction 0.5, slipping along x at 0.1 mm/s (far
  // below the 1 mm/s regularization: every patch sticks, its gamma at its own cap). Its
  // bottom nodes are shared by several elements' patches. One explicit step of the
  // ground's friction: with the per-patch caps alone the worst node would keep -3.57 of
  // its slip (measured with the shared pass taken out: a rate of 4.6, over the 2 that
  // keeps an explicit damper stable); with the shared cap each keeps at least half.
  sim::Body b = testing::blockBody("b", 3, 2, 2, Vec3(0.06, 0.04, 0.04), test::testMaterial(), Vec3(0, 0, -1e-3),
                                   Vec3(1e-4, 0, 0));
  // The ground's x forces with friction, less the same without it (the pressure on the
  // submerged side faces pushes nodes along x too).
  const double h = 1e-5;
  auto xForces = [&](double friction) {
    GroundSettings g;
    g.stiffness = 100 * (b.material.lambda + 2 * b.material.mu) / 0.02;  // N/m^3
    g.friction = friction;
    g.restitution = 1;  // no damper on the rigid motion
    GroundContact ground(g);
    std::vector<sim::Body> bodies{b};
    sim::NodeForces f(1, std::vector<Vec3>(b.mesh.nodeCount(), Vec3::Zero()));
    ground.beginStep(h);
    ground.addForces(std::span<const sim::Body>(bodies), 0, f);
    std::vector<double> x;
    for (const Vec3& v : f[0]) x.push_back(v.x());
    return x;
  };
  const std::vector<double> with = xForces(0.5), without = xForces(0);
  double least = 1, most = 0;  // of v_x' / v_x over the nodes the floor touches
  int touched = 0;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    const double friction = with[n] - without[n];
    if (friction == 0) continue;
    const double kept = 1 + h * friction / b.mesh.mass[n] / 1e-4;
    least = std::min(least, kept);
    most = std::max(most, kept);
    ++touched;
  }
  double pressure = 0, largest = 0;
  for (std::size_t n = 0; n < with.size(); ++n) {
    pressure = std::max(pressure, std::abs(without[n]));
    largest = std::max(largest, std::abs(with[n] - without[n]));
  }
  std::printf("largest x force: pressure %.3g N, friction %.3g N\n", pressure, largest);
  std::printf("%d nodes with friction: each keeps %.3f to %.3f of its slip\n", touched, least, most);
  ASSERT_GT(touched, 8);
  // The bound is 0.5 on the rows' sums; the per-node loss for a uniform slip is the row
  // sum of what acts, to the rounding of the difference of the force sums (the pressure's
  // x forces are about 3e3 times the friction's here, their rounding 1e-12 of the slip).
  EXPECT_GE(least, 0.5 - 1e-9);
  // The friction still holds: where the cap binds a node loses near half (not a
  // needlessly weak friction).
  EXPECT_LT(least, 0.75);
}


TEST(SharedStickCap, TwoBlocksSlippingOverEachOtherKeepAtLeastHalfTheirSlipAtEveryNode) {
  // The same for fragment pairs: a 10 cm block (3 x 3 x 2 cubes) pressed 1 mm into one
  // below it (2 x 2 x 2, meshed apart), the top moving at +v0/2 and the bottom at -v0/2
  // along x (a slip of v0 = 0.1 mm/s), friction 0.5, both at the potential law's
  // automatic stiffness. Each pair's patch has the two elements' eight nodes, each node in
  // many pairs. With every node moving at v0/2 against the pairs' weights' signs, a row
  // sum of at most 0.5 bounds each node's change: every node keeps at least half of
  // its own speed along x after one step (0.162 with the shared pass taken out).
  const sim::Material mat = test::testMaterial();
  const double side = 0.1, d = 1e-3, v0 = 1e-4, h = 1e-6;
  auto xForces = [&](double friction, std::vector<sim::Body>& bodies) {
    bodies.clear();
    bodies.push_back(testing::blockBody("low", 2, 2, 2, Vec3(side, side, side), mat, Vec3::Zero(),
                                        Vec3(-v0 / 2, 0, 0)));
    bodies.push_back(testing::blockBody("high", 3, 3, 2, Vec3(side, side, side), mat, Vec3(0, 0, side - d),
                                        Vec3(v0 / 2, 0, 0)));
    TetContactSettings settings;
    settings.friction = friction;
    settings.restitution = 1;  // no damper between the pieces' rigid motions
    TetContact contact(settings);
    sim::NodeForces f(2);
    for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
    contact.beginStep(h);
    contact.addForces(bodies, 0, f);
    return f;
  };
  std::vector<sim::Body> bodies;
  const sim::NodeForces with = xForces(0.5, bodies), without = xForces(0, bodies);
  double least = 1, most = 0;  // of each node's own v_x kept after the step
  int touched = 0;
  for (int b = 0; b < 2; ++b)
    for (std::size_t n = 0; n < bodies[b].mesh.nodeCount(); ++n) {
      const double friction = with[b][n].x() - without[b][n].x();
      if (friction == 0) continue;
      const double vx = b == 1 ? v0 / 2 : -v0 / 2;
      const double kept = 1 + h * friction / bodies[b].mesh.mass[n] / vx;
      least = std::min(least, kept);
      most = std::max(most, kept);
      ++touched;
    }
  std::printf("%d nodes with friction: each keeps %.3f to %.3f of its speed\n", touched, least, most);
  ASSERT_GT(touched, 16);
  // 1e-9: the rounding of the difference of the force sums, as above.
  EXPECT_GE(least, 0.5 - 1e-9);
  // The cap binds (a node near the half), or the setup would not test it.
  EXPECT_LT(least, 0.75);
}

}  // namespace
}  // namespace fracture::collide
