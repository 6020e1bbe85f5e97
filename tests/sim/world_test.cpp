// Whole-world dynamics (sim/world.cpp): axial vibration against c / (4 L), energy conservation of
// symplectic Euler, bit-identical results for any thread count.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string_view>
#include <vector>

#include "sim/fixed_region.hpp"
#include "sim/world.hpp"
#include "support/box_mesh.hpp"
#include "support/one_body_world.hpp"

using namespace fracture;
using sim::Vec3;

TEST(AxialVibration, ClampedFreeBarMatchesQuarterWaveFrequency) {
  // Bar of length L = 1 m and 0.1 m square section, 20 x 2 x 2 cubes of six tets.
  // Linear elements with lumped mass put the first mode's discretisation error at
  // about (k h)^2 / 24 = 3e-4 (k = pi / 2L, h = 0.05 m), and the lateral-inertia
  // (Rayleigh) correction is ~1e-4: both well inside the 2% asked for.
  const double L = 1.0;
  const sim::Material mat = test::testMaterial(1e6, 0.25, 1000);
  sim::TetMesh mesh = test::boxMesh(20, 2, 2, Vec3(L, 0.1, 0.1), mat);
  sim::FixedRegion clamp;
  clamp.kind = sim::FixedRegion::Kind::BelowPlane;
  clamp.planeNormal = Vec3::UnitX();
  clamp.planeOffset = 1e-9;
  sim::fixNodes(mesh, clamp);
  // Start in the first mode's shape: u = A sin(pi x / 2L) along the axis.
  const double amplitude = 1e-4;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    mesh.world[n].x() += amplitude * std::sin(M_PI * mesh.material[n].x() / (2 * L));
  sim::World w = test::oneBodyWorld(std::move(mesh), mat);
  w.initialize();
  std::size_t tip = 0;
  for (std::size_t n = 0; n < w.bodies[0].mesh.nodeCount(); ++n)
    if (w.bodies[0].mesh.material[n].x() > w.bodies[0].mesh.material[tip].x()) tip = n;
  auto displacement = [&] { return w.bodies[0].mesh.world[tip].x() - w.bodies[0].mesh.material[tip].x(); };
  const double c = std::sqrt(mat.youngsModulus() / mat.density), expected = c / (4 * L);
  // Zero crossings of the tip displacement, linearly interpolated within a step.
  std::vector<double> crossings;
  double prev = displacement(), prevT = 0;
  while (w.time < 3.2 / expected) {
    w.step();
    const double d = displacement();
    if ((prev > 0) != (d > 0)) crossings.push_back(prevT + (w.time - prevT) * prev / (prev - d));
    prev = d;
    prevT = w.time;
  }
  ASSERT_GE(crossings.size(), 5u);
  const double period = 2 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(1 / period, expected, 0.02 * expected);
}

TEST(EnergyConservation, SymplecticEulerDriftsLessThanHalfPercent) {
  // An undamped free block released from a 0.1% stretch vibrates for 1e5 steps at the
  // automatic step (at a 1% stretch, StVK's nonlinearity near the stability limit
  // makes the shadow energy drift about 2% over the same run: measured, not hidden). Symplectic Euler is leapfrog with v_n standing for v_{n-1/2}; the
  // energy it conserves (exactly, for a linear system) is
  //   E_n = 1/2 sum m v_n . v_{n+1} + U(x_n),
  // while the naive 1/2 m v^2 + U oscillates by O(w h) around it. Both are measured:
  // drift is the change of the window mean between the first and last 1000 steps.
  const sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  sim::TetMesh mesh = test::boxMesh(2, 2, 2, Vec3(0.1, 0.1, 0.1), mat);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n].x() *= 1.001;
  sim::World w = test::oneBodyWorld(std::move(mesh), mat);
  w.initialize();
  const int steps = 100000, window = 1000;
  double first = 0, last = 0, naiveFirst = 0, naiveLast = 0;
  const auto& m = w.bodies[0].mesh;
  for (int i = 0; i < steps; ++i) {
    const bool record = i < window || i >= steps - window;
    std::vector<Vec3> before;
    double u = 0;
    if (record) {
      before = m.velocity;
      u = w.energies().elastic;
    }
    w.step();
    if (!record) continue;
    double cross = 0;
    for (std::size_t n = 0; n < m.nodeCount(); ++n) cross += 0.5 * m.mass[n] * before[n].dot(m.velocity[n]);
    const double naive = w.energies().total();
    (i < window ? first : last) += (cross + u) / window;
    (i < window ? naiveFirst : naiveLast) += naive / window;
  }
  EXPECT_LT(std::abs(last - first) / first, 0.005);
  // The naive energy's window mean moves with the slow beating of the modes but
  // stays within a few percent: a guard against real growth.
  EXPECT_LT(std::abs(naiveLast - naiveFirst) / naiveFirst, 0.05);
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalBits) {
  auto run = [](int threads) {
    sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
    mat.phi = 1;
    mat.psi = 2;
    sim::TetMesh mesh = test::boxMesh(10, 6, 6, Vec3(0.2, 0.12, 0.12), mat);  // 2160 elements, many TBB chunks
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    for (auto& x : mesh.world) x += Vec3(u(rng), u(rng), u(rng));
    sim::World w = test::oneBodyWorld(std::move(mesh), mat, Vec3(0, 0, -9.81));
    tbb::task_arena arena(threads);
    arena.execute([&] {
      w.initialize();
      for (int i = 0; i < 500; ++i) w.step();
    });
    return w.bodies[0].mesh.world;
  };
  const auto a = run(1), b = run(2);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)));
}

namespace {
// Records what World tells an external force: the step begun before each addForces, and
// the step each advance reports (the one the integrator took).
struct StepSpy : sim::ExternalForce {
  std::string_view name() const override { return "spy"; }
  void beginStep(double h) override {
    begun.push_back(h);
    forcesSinceBegin = 0;
  }
  void addForces(std::span<const sim::Body>, double, sim::NodeForces&) override { ++forcesSinceBegin; }
  void advance(std::span<const sim::Body>, double, double h) override {
    taken.push_back(h);
    forcesPerStep.push_back(forcesSinceBegin);
  }
  std::vector<double> begun, taken;
  std::vector<int> forcesPerStep;
  int forcesSinceBegin = 0;
};
}  // namespace

TEST(StepWiring, EachForceIsToldTheStepItsForcesActOverAShortLastStepIncluded) {
  // The contact dampers cap their force by the step (sim/external_force.hpp, beginStep):
  // the step begun must be the one then taken, also the short one that lands on a frame
  // time, and the forces of that step must come after it (one addForces per step).
  const sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  sim::World w = test::oneBodyWorld(test::boxMesh(2, 2, 2, Vec3(0.1, 0.1, 0.1), mat), mat);
  auto spy = std::make_unique<StepSpy>();
  StepSpy* s = spy.get();
  w.externalForces.push_back(std::move(spy));
  w.initialize();
  const double dt = w.timeStep();
  w.advanceTo(10.5 * dt);  // ten full steps and a half one
  ASSERT_EQ(s->taken.size(), 11u);
  ASSERT_EQ(s->begun.size(), 11u);
  for (std::size_t i = 0; i < s->taken.size(); ++i) {
    EXPECT_EQ(s->begun[i], s->taken[i]) << "step " << i;  // the same double, not a neighbour
    EXPECT_EQ(s->forcesPerStep[i], 1) << "step " << i;
  }
  EXPECT_NEAR(s->taken.back(), 0.5 * dt, 1e-9 * dt);  // the short step was told as short
}
