// integrator.method: auto (sim/integrator_choice.hpp): imex exactly when its stable-step
// bound exceeds symplectic Euler's by more than kImexStepGain, from the bounds the world
// itself computes.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/integrator_choice.hpp"
#include "sim/world.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;
using sim::Vec3;

namespace {

// Table 1's bowl clay, its viscosities scaled by `viscosity` (1: Table 1's).
sim::Material clay(double viscosity) {
  sim::Material m;
  m.name = "clay";
  m.lambda = 2.65e6, m.mu = 3.97e6, m.phi = 264 * viscosity, m.psi = 397 * viscosity, m.density = 1013;
  return m;
}

sim::World blockOf(const sim::Material& m) {
  sim::World w;
  sim::Body b;
  b.name = "block";
  b.material = m;
  b.mesh = test::boxMesh(4, 4, 4, Vec3(0.02, 0.02, 0.02), m);  // 5 mm cubes
  w.bodies.push_back(std::move(b));
  return w;
}

double boundWith(sim::World& w, sim::Integrator i) {
  w.integrator = i;
  return w.stableStepBound().step;
}

}  // namespace

TEST(IntegratorChoice, TableOneClayTakesImexAndReportsBothBounds) {
  sim::World w = blockOf(clay(1));
  const sim::IntegratorChoice c = sim::chooseIntegrator(w);
  EXPECT_EQ(c.integrator, sim::Integrator::Imex);
  EXPECT_EQ(w.integrator, sim::Integrator::Imex);
  // The reported bounds are the world's own, bit for bit.
  EXPECT_EQ(c.explicitBound, boundWith(w, sim::Integrator::SymplecticEuler));
  EXPECT_EQ(c.imexBound, boundWith(w, sim::Integrator::Imex));
  // Table 1's damping time 1e-4 s: the gain grows as the elements shrink (omega_max
  // ~ c / h); on 5 mm cubes it clears the threshold twice over (bowl_3 at 1.5 cm with its
  // contact terms: 23x; a 2 cm clay block without them: 2.4x, which keeps symplectic Euler).
  EXPECT_GT(c.imexBound / c.explicitBound, 2 * sim::kImexStepGain);
}

TEST(IntegratorChoice, NoViscosityKeepsSymplecticEulerAtTheSameBound) {
  sim::World w = blockOf(clay(0));
  const sim::IntegratorChoice c = sim::chooseIntegrator(w);
  EXPECT_EQ(c.integrator, sim::Integrator::SymplecticEuler);
  EXPECT_EQ(c.imexBound, c.explicitBound);  // the same Gershgorin bound, no damping in either
}

// The threshold: the viscosity scale at which the gain is exactly kImexStepGain is found
// by bisection (the gain rises monotonically with the damping time); 2% below it the
// choice is symplectic Euler, 2% above it imex.
TEST(IntegratorChoice, ImexExactlyAboveTheStepGainThreshold) {
  const auto gain = [](double scale) {
    sim::World w = blockOf(clay(scale));
    const sim::IntegratorChoice c = sim::chooseIntegrator(w);
    return c.imexBound / c.explicitBound;
  };
  double lo = 1e-4, hi = 1;
  ASSERT_LT(gain(lo), sim::kImexStepGain);
  ASSERT_GT(gain(hi), sim::kImexStepGain);
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    (gain(mid) > sim::kImexStepGain ? hi : lo) = mid;
  }
  sim::World below = blockOf(clay(lo / 1.02));
  EXPECT_EQ(sim::chooseIntegrator(below).integrator, sim::Integrator::SymplecticEuler);
  sim::World above = blockOf(clay(hi * 1.02));
  EXPECT_EQ(sim::chooseIntegrator(above).integrator, sim::Integrator::Imex);
}
