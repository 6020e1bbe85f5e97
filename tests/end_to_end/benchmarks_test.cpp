// The benchmark problems of scenes/benchmarks/ at their reference settings, against
// their exact answers, and the measured convergence orders on the axial bar.
// Every bound is the measured error with a margin, so an accuracy regression fails.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/study/probe_run.hpp"
#include "app/scene/scene.hpp"
#include "app/study/study.hpp"

using namespace fracture;

namespace {

app::Scene benchmark(const std::string& name) {
  return app::loadScene(std::string(FRACTURE_SOURCE_DIR) + "/scenes/benchmarks/" + name + ".yaml");
}

const app::Quantity& quantity(const app::ProbeResult& r, const std::string& name) {
  for (const app::Quantity& q : r.quantities)
    if (q.name == name) return q;
  throw std::runtime_error("no quantity " + name);
}

// The axial bar started in the mesh's own first mode (no other mode excited), so
// frequency differences between steps are the integrator's alone.
app::Scene discreteModeBar() {
  app::Scene s = benchmark("axial_bar");
  s.measure->discreteMode = true;
  s.measure->periods = 10;
  return s;
}

}  // namespace

TEST(AxialBarBenchmark, FrequencyWithinOnePermilleOfQuarterWave) {
  const app::ProbeResult r = app::runProbe(benchmark("axial_bar"), {});
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  // Measured 2.5e-4 (gmsh mesh 0.05, 434 tets): lumped linear elements predict
  // (k h)^2 / 24 = 2.6e-4 at h = 0.05. The bound leaves 4x for another gmsh's mesh.
  EXPECT_LT(quantity(r, "axial_frequency").error(), 1e-3);
}

TEST(CantileverBenchmark, TipDeflectionAndFrequencyWithinLockingBounds) {
  const app::ProbeResult r = app::runProbe(benchmark("cantilever"), {});
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  // About four linear tets through the thickness lock in bending: measured 15.3% too
  // little deflection and an 8.5% too high frequency against Euler-Bernoulli (the
  // same 18% excess stiffness seen twice; shear adds under 1% at L / h = 10).
  // Bounds: measured plus a third.
  EXPECT_LT(quantity(r, "tip_deflection").error(), 0.20);
  EXPECT_LT(quantity(r, "bending_frequency").error(), 0.115);
  // Locking stiffens, never softens: both errors have that sign.
  EXPECT_LT(quantity(r, "tip_deflection").measured, quantity(r, "tip_deflection").exact);
  EXPECT_GT(quantity(r, "bending_frequency").measured, quantity(r, "bending_frequency").exact);
}

TEST(HertzBenchmark, PeakForceAndContactTimeWithinFivePercent) {
  const app::ProbeResult r = app::runProbe(benchmark("hertz_sphere"), {});
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  // Measured 2.6% (peak force) and 1.7% (contact time) at mesh 0.006 (contact radius
  // 10 mm, under two elements): the penalty plane's compliance and the quasi-static
  // assumption (contact time 7x the wave transit) each cost a few percent.
  EXPECT_LT(quantity(r, "peak_force").error(), 0.05);
  EXPECT_LT(quantity(r, "contact_time").error(), 0.05);
}

TEST(EnergyDriftBenchmark, SymplecticEulerDriftsUnderTwoPermilleIn1e5Steps) {
  const app::ProbeResult r = app::runProbe(benchmark("energy_drift"), {});
  ASSERT_TRUE(r.failure.empty()) << r.failure;
  ASSERT_EQ(r.steps, 100000);
  // Measured -3.6e-4 over 1e5 steps at the automatic step (StVK's nonlinearity at a
  // 0.1% stretch); a real instability grows without bound, far past 2e-3.
  EXPECT_LT(quantity(r, "energy_drift").error(), 2e-3);
}

TEST(EnergyDriftBenchmark, ForwardEulerWithoutDampingRefusesToStart) {
  app::ProbeSettings s;
  s.integrator = sim::Integrator::ForwardEuler;
  const app::ProbeResult r = app::runProbe(benchmark("energy_drift"), s);
  EXPECT_TRUE(r.unstable);
  EXPECT_NE(r.failure.find("no stable time step"), std::string::npos) << r.failure;
  EXPECT_EQ(r.steps, 0);
}

TEST(ConvergenceOrder, SymplecticEulerIsSecondOrderInTime) {
  // Structured mesh 0.1 (60 tets), the discrete first mode, 10 periods; error of each
  // factor against the 0.025 run. Leapfrog's frequency error is (w h)^2 / 24: order 2.
  app::ProbeSettings base;
  base.structured = true;
  base.meshSize = 0.1;
  const app::Study study =
      app::runStudy(discreteModeBar(), {sim::Integrator::SymplecticEuler}, {0.8, 0.4, 0.2, 0.1, 0.025}, {0.1}, true, base);
  ASSERT_EQ(study.orders.size(), 2u);
  EXPECT_EQ(study.orders[0].kind, "time");
  EXPECT_EQ(study.orders[0].points, 4);
  // Measured 2.03; the issue asks for theory within 0.3.
  EXPECT_NEAR(study.orders[0].order, 2.0, 0.3);
}

TEST(ConvergenceOrder, LinearTetsAreSecondOrderInFrequencyUnderMeshRefinement) {
  // Structured meshes 0.1, 0.05, 0.025 (60, 480, 3840 tets) at a tenth of the stable
  // step, so the time error ((w dt)^2 / 24 < 2e-6) is far below the mesh's.
  app::ProbeSettings base;
  base.structured = true;
  const app::Study study =
      app::runStudy(benchmark("axial_bar"), {sim::Integrator::SymplecticEuler}, {0.1}, {0.1, 0.05, 0.025}, true, base);
  ASSERT_EQ(study.orders.size(), 2u);
  EXPECT_EQ(study.orders[1].kind, "space");
  EXPECT_EQ(study.orders[1].points, 3);
  // Eigenfrequencies of linear elements converge at order 2 (the energy norm's
  // square); measured 1.76 (errors 1.0e-3, 3.0e-4, 8.7e-5, still approaching the
  // asymptote as the cross-section refines with the length); the issue asks for
  // theory within 0.3.
  EXPECT_NEAR(study.orders[1].order, 2.0, 0.3);
}

TEST(ConvergenceOrder, ReferenceFactorMeasuresTheTimeErrorAlone) {
  // damped_bar_clay on the structured 0.1 mesh (60 tets): with --reference-factor the
  // error is against symplectic Euler at that factor on the same mesh, not against
  // c / (4 L) (whose spatial error, ~1e-2 on this mesh, no step reduces).
  app::ProbeSettings base;
  base.structured = true;
  base.meshSize = 0.1;
  const app::Study study = app::runStudy(benchmark("damped_bar_clay"),
                                         {sim::Integrator::SymplecticEuler, sim::Integrator::Imex}, {0.8, 0.2}, {0.1},
                                         true, base, 0.02);
  ASSERT_EQ(study.references.size(), 1u);
  const double ref = study.references[0].result.quantities[0].measured;
  ASSERT_EQ(study.runs.size(), 4u);
  for (const app::StudyRun& r : study.runs) {
    ASSERT_TRUE(r.result.failure.empty()) << r.result.failure;
    const double measured = r.result.quantities[0].measured;
    EXPECT_DOUBLE_EQ(r.errors[0], std::abs(measured - ref) / std::abs(ref));
    // Time error only: far below the spatial error of this mesh.
    EXPECT_LT(r.errors[0], 0.1 * r.result.quantities[0].error());
  }
  // A smaller step is closer to the reference, for both integrators.
  EXPECT_LT(study.runs[1].errors[0], study.runs[0].errors[0]);
  EXPECT_LT(study.runs[3].errors[0], study.runs[2].errors[0]);
}
