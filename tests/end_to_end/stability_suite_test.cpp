// The stability suite of scenes/stability/: each stiff or extreme case runs stably or
// stops with an error that names the cause and a step that works, as the table in
// README.md's "Stability" section says. The test prints that table's rows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/scene/scene.hpp"
#include "app/run/world_builder.hpp"
#include "sim/error.hpp"

using namespace fracture;

namespace {

struct Outcome {
  double step = 0;        // s, the step the world chose (0 if it never started)
  long long steps = 0;
  double drift = NAN;     // (E_end - E_start - injected) / energy scale of the monitor
  double growth = NAN;    // final bounding-box diagonal / initial one
  bool finite = true;
  std::string error;      // empty: ran to the end
  ErrorKind kind{};
};

double diagonal(const sim::World& w) {
  sim::Vec3 lo = sim::Vec3::Constant(INFINITY), hi = -lo;
  for (const auto& b : w.bodies)
    for (const sim::Vec3& x : b.mesh.world) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
  return (hi - lo).norm();
}

// Runs the scene's duration headless; `step` > 0 replaces its time step, `model`
// every material's elastic law.
Outcome run(const std::string& name, double step = 0,
            sim::ElasticModel model = sim::ElasticModel::StVenantKirchhoff) {
  app::Scene scene = app::loadScene(std::string(FRACTURE_SOURCE_DIR) + "/scenes/stability/" + name + ".yaml");
  if (step > 0) scene.timeStep = step;
  for (auto& [key, material] : scene.materials) material.model = model;
  Outcome o;
  sim::World w;
  try {
    w = std::move(app::buildWorld(scene).world);
  } catch (const Error& e) {
    o.error = e.what();
    o.kind = e.kind();
    return o;
  }
  o.step = w.timeStep();
  const double e0 = w.energies().total(), d0 = diagonal(w);
  try {
    for (int k = 1; k <= scene.frameCount(); ++k) w.advanceTo(k / scene.frameRate);
  } catch (const Error& e) {
    o.error = e.what();
    o.kind = e.kind();
  }
  o.steps = w.steps;
  const sim::Energies e = w.energies();
  o.drift = (e.total() - e.injected - e0) / w.monitor.energyScale();
  o.growth = diagonal(w) / d0;
  for (const auto& b : w.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n)
      o.finite = o.finite && b.mesh.world[n].allFinite() && b.mesh.velocity[n].allFinite();
  return o;
}

void printRow(const std::string& name, const Outcome& o) {
  std::printf("| %s | %.3g s | %lld | %s | %s |\n", name.c_str(), o.step, o.steps,
              std::isfinite(o.drift) ? (std::to_string(std::lround(o.drift * 1e4) / 100.0).substr(0, 5) + "%").c_str() : "-",
              o.error.empty() ? "stable" : o.error.c_str());
}

// A stable case: no error, finite state, the geometry not exploded (a body that grows
// past twice its start has blown up: these drops and impacts only compress), and the
// energy not grown by more than a tenth of the scene's energy scale.
void expectStable(const std::string& name, sim::ElasticModel model = sim::ElasticModel::StVenantKirchhoff) {
  const Outcome o = run(name, 0, model);
  printRow(model == sim::ElasticModel::StVenantKirchhoff ? name : name + " with model: stable_neo_hookean", o);
  EXPECT_TRUE(o.error.empty()) << name << ": " << o.error;
  EXPECT_TRUE(o.finite) << name;
  EXPECT_GT(o.steps, 0) << name;
  EXPECT_LT(o.growth, 2.0) << name;
  EXPECT_LT(o.drift, 0.1) << name;
}

// A refused or stopped case: the expected kind of error, naming its cause and a fix.
void expectStopped(const std::string& name, ErrorKind kind, const std::string& cause, const std::string& fix) {
  const Outcome o = run(name);
  printRow(name, o);
  EXPECT_EQ(int(o.kind), int(kind)) << name << ": " << o.error;
  EXPECT_NE(o.error.find(cause), std::string::npos) << name << ": " << o.error;
  EXPECT_NE(o.error.find(fix), std::string::npos) << name << ": " << o.error;
  EXPECT_TRUE(o.finite) << name;
}

// Issue 22's collapse cases: under St. Venant-Kirchhoff an element is crushed through
// zero volume at a rate the step resolves. The monitor must say so and advise the
// inversion-robust model, not a step; following that advice, the run completes. A half
// step meets the same collapse (the advice not to shrink the step is right).
void expectCollapseThatTheModelFixes(const std::string& name) {
  const Outcome o = run(name);
  printRow(name, o);
  EXPECT_EQ(int(o.kind), int(ErrorKind::Unstable)) << name << ": " << o.error;
  EXPECT_NE(o.error.find("crushed over many steps"), std::string::npos) << name << ": " << o.error;
  EXPECT_NE(o.error.find("Use model: stable_neo_hookean"), std::string::npos) << name << ": " << o.error;
  EXPECT_EQ(o.error.find("Try integrator.time_step"), std::string::npos) << name << ": " << o.error;
  const Outcome half = run(name, 0.5 * o.step);
  printRow(name + " at half the step", half);
  EXPECT_NE(half.error.find("Use model: stable_neo_hookean"), std::string::npos) << name << ": " << half.error;
  expectStable(name, sim::ElasticModel::StableNeoHookean);
}

}  // namespace

TEST(StabilitySuite, TwoHundredMetresPerSecondImpactCollapsesUntilTheNeoHookeanModel) {
  expectCollapseThatTheModelFixes("impact_200ms");
}
TEST(StabilitySuite, KilopascalCubeUnderGravityCollapsesUntilTheNeoHookeanModel) {
  expectCollapseThatTheModelFixes("soft_1kpa");
}
// The third case did not reproduce with these constants (scene header): both
// laws run it to its end.
TEST(StabilitySuite, TenMetreRockSphereRunsUnderEitherModel) {
  expectStable("rock_sphere_10m");
  expectStable("rock_sphere_10m", sim::ElasticModel::StableNeoHookean);
}

TEST(StabilitySuite, GlassStiffnessRunsStably) { expectStable("glass"); }
TEST(StabilitySuite, NearlyIncompressibleRunsStably) { expectStable("nearly_incompressible"); }
TEST(StabilitySuite, UndampedSymplecticEulerRunsStably) { expectStable("undamped_symplectic_euler"); }
TEST(StabilitySuite, UndampedForwardEulerRefusesWithAStepThatWorks) {
  expectStopped("undamped_forward_euler", ErrorKind::Unstable, "no stable time step", "symplectic_euler");
}
TEST(StabilitySuite, UndampedTaylorRefusesWithAStepThatWorks) {
  expectStopped("undamped_taylor2", ErrorKind::Unstable, "no stable time step", "symplectic_euler");
}
TEST(StabilitySuite, HeavyDampingRunsStablyAtTheDampingLimitedStep) { expectStable("heavy_damping"); }
TEST(StabilitySuite, HundredMetresPerSecondImpactRunsStably) { expectStable("impact_100ms"); }
TEST(StabilitySuite, SliverElementsRunStably) { expectStable("sliver"); }
TEST(StabilitySuite, ZeroToughnessStopsAtTheMeshBudget) {
  // Every node fails at every step and the mesh grows without bound: the scene's
  // limits budget stops it within about 120 steps (without it the run takes minutes).
  expectStopped("zero_toughness", ErrorKind::Budget, "past the budget", "raise the limit");
}
TEST(StabilitySuite, MillimetreObjectRunsStably) { expectStable("tiny_1mm"); }
TEST(StabilitySuite, TenMetreObjectRunsStably) { expectStable("large_10m"); }
TEST(StabilitySuite, StepAboveTheBoundStopsNamingAStepThatWorks) {
  expectStopped("step_above_bound", ErrorKind::Unstable, "simulation unstable", "Try integrator.time_step");
  // The step the message suggests must work: rerun the scene with it.
  const std::string message = run("step_above_bound").error;
  const std::string key = "Try integrator.time_step: ";
  const std::size_t at = message.find(key);
  ASSERT_NE(at, std::string::npos) << message;
  const double suggested = std::stod(message.substr(at + key.size()));
  ASSERT_GT(suggested, 0);
  const Outcome o = run("step_above_bound", suggested);
  printRow("step_above_bound at the suggested step", o);
  EXPECT_TRUE(o.error.empty()) << o.error;
  EXPECT_LT(o.growth, 2.0);
  EXPECT_LT(o.drift, 0.1);
}

// A body starting in the floor stops before the first step with its cause (the body,
// the plane, the depth: 0.01 - 0.0086 = 0.0014 m), not with a step advice.
TEST(StabilitySuite, StartInTheFloorStopsBeforeTheFirstStepNamingTheDepth) {
  const Outcome o = run("start_in_floor");
  EXPECT_EQ(o.kind, ErrorKind::Input) << o.error;
  EXPECT_EQ(o.steps, 0);
  EXPECT_NE(o.error.find("body 'slab' starts 0.0014 m deep in the plane obstacles[0]"), std::string::npos) << o.error;
}
