// The automatic step's oscillator bounds against their closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/time_step.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;

TEST(TimeStep, SymplecticEulerUndampedBoundIsTwoOverOmega) {
  // Closed form 2 / w; bisection runs to 1e-14 relative.
  EXPECT_NEAR(sim::oscillatorStableStep(sim::Integrator::SymplecticEuler, 1000, 0), 2e-3, 1e-12);
}

TEST(TimeStep, SymplecticEulerDampedBoundMatchesClosedForm) {
  const double w = 1000, z = 0.7;  // 2 (sqrt(1 + z^2) - z) / w (docs/method.md sec. 3)
  EXPECT_NEAR(sim::oscillatorStableStep(sim::Integrator::SymplecticEuler, w, z),
              2 * (std::sqrt(1 + z * z) - z) / w, 1e-12);
}

TEST(TimeStep, SymplecticClosedFormIsTheSystemSearchsStep) {
  // symplecticStableStep against the search over every mode, for symplectic Euler and
  // imex, undamped to overdamped (w dampingTime / 2 from 0 to 5). The search stops at
  // 1e-14 relative and counts |eigenvalue| <= 1 + 1e-13 as stable, which moves its
  // answer by up to about 1e-13 relative (measured at most 4.3e-14 here): 1e-12 allowed.
  for (const sim::Integrator integrator : {sim::Integrator::SymplecticEuler, sim::Integrator::Imex})
    for (const double w : {1e2, 3.7e4, 1e8})
      for (const double zeta : {0.0, 1e-3, 0.1, 0.7, 5.0}) {
        const double dampingTime = 2 * zeta / w;
        const double search = sim::systemStableStep(integrator, w, dampingTime);
        EXPECT_NEAR(sim::symplecticStableStep(w, dampingTime), search, 1e-12 * search)
            << "w " << w << ", zeta " << zeta;
      }
}

TEST(TimeStep, ForwardEulerNeedsDamping) {
  EXPECT_EQ(sim::oscillatorStableStep(sim::Integrator::ForwardEuler, 1000, 0), 0.0);
  // Underdamped: |1 + h lambda| <= 1 exactly for h <= 2 zeta / w.
  EXPECT_NEAR(sim::oscillatorStableStep(sim::Integrator::ForwardEuler, 1000, 0.1), 2e-4, 1e-12);
  EXPECT_EQ(sim::oscillatorStableStep(sim::Integrator::Taylor2, 1000, 0), 0.0);
}

TEST(TimeStep, ForwardEulerWithStiffnessDampingStepsAtTheDampingTime) {
  // Every mode with damping ratio w tau / 2 < 1 needs h <= 2 zeta / w = tau exactly
  // (|1 + h lambda|^2 = 1 - w^2 h tau + w^2 h^2); here w_max tau = 0.2, so all modes
  // are underdamped and the system step is tau. Without damping there is still none.
  // Tolerance: the stability test allows |eigenvalue| up to 1 + 1e-13 (rounding), which
  // at w_max lets h exceed tau by about 1e-10 s.
  EXPECT_NEAR(sim::systemStableStep(sim::Integrator::ForwardEuler, 1e4, 2e-5), 2e-5, 1e-9);
  EXPECT_EQ(sim::systemStableStep(sim::Integrator::ForwardEuler, 1e4, 0), 0.0);
  EXPECT_EQ(sim::systemStableStep(sim::Integrator::Taylor2, 1e4, 0), 0.0);
}

TEST(TimeStep, ElementBoundExceedsCourantEstimate) {
  // The element eigenvalue bound must be at least as strict as the classic estimate
  // c / h_alt for a regular-ish element: w_max >= 2 c / h_alt (docs/method.md's single
  // element bound 0.51..0.87 h/c corresponds to w_max h / c in 2.3..3.9).
  const sim::Material mat = test::testMaterial(1e6, 0.25, 1000);
  const sim::TetMesh m = test::boxMesh(1, 1, 1, sim::Vec3(0.1, 0.1, 0.1), mat);
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const auto& t = m.elements[e];
    const double h = sim::minimumAltitude({m.material[t[0]], m.material[t[1]], m.material[t[2]], m.material[t[3]]});
    const double ratio = std::sqrt(m.omegaSqBound[e]) * h / mat.dilatationalWaveSpeed();
    EXPECT_GT(ratio, 2.0);
    EXPECT_LT(ratio, 6.0);  // and not absurdly pessimistic
  }
}
