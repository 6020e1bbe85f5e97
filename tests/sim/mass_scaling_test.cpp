// Selective mass scaling (sim/mass_scaling.hpp): momentum and kinetic energy under the
// mass addition, every element's own step at or above the target, the budget, the
// world's step after remeshing slivers, and bits for 1 and 2 threads.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <random>

#include "sim/mass_scaling.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/remesh.hpp"
#include "sim/time_step.hpp"
#include "sim/world.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

Material clay() { return testing::testMaterial(1e7, 0.25, 1000, 1.0, 1e-5); }

// A jittered block with random velocities, cut `cuts` times at random nodes with the
// default sliver guard (10% of the parent's volume), as a crack front leaves it.
TetMesh slicedBlock(const Material& m, int cuts, unsigned seed) {
  testing::GridSpec g;
  g.nx = g.ny = g.nz = 4;
  g.jitter = 0.2;
  g.seed = seed;
  TetMesh mesh = testing::buildGridMesh(g, m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (Vec3& v : mesh.velocity) v = Vec3(u(rng), u(rng), u(rng));
  RemeshSettings settings;
  settings.minVolumeFraction = 0.1;  // the default guard
  for (int k = 0; k < cuts; ++k) {
    const int32_t node = std::uniform_int_distribution<int32_t>(0, int32_t(mesh.nodeCount()) - 1)(rng);
    splitNode(mesh, m, node, Vec3(u(rng), u(rng), u(rng)).normalized(), settings);
  }
  return mesh;
}

double maxOmegaSq(const TetMesh& mesh) { return *std::max_element(mesh.omegaSqBound.begin(), mesh.omegaSqBound.end()); }

Vec3 momentum(const TetMesh& mesh) {
  Vec3 p = Vec3::Zero();
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) p += mesh.mass[n] * mesh.velocity[n];
  return p;
}

double kinetic(const TetMesh& mesh) {
  double k = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) k += 0.5 * mesh.mass[n] * mesh.velocity[n].squaredNorm();
  return k;
}

double momentumScale(const TetMesh& mesh) {
  double s = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) s += mesh.mass[n] * mesh.velocity[n].norm();
  return s;
}

struct Scaled {
  TetMesh before, after;
  MassScalingResult result;
  double cap = 0, hTarget = 0;
};

// The block before any cut sets the first step; the target is half of it.
Scaled scaleSlicedBlock(double budgetFraction) {
  const Material m = clay();
  Scaled s;
  const TetMesh uncut = slicedBlock(m, 0, 7);
  const double first = kDefaultSafetyFactor * systemStableStep(Integrator::SymplecticEuler,
                                                               std::sqrt(maxOmegaSq(uncut)), m.dampingTime());
  s.hTarget = 0.5 * first;
  s.cap = omegaSqForStep(Integrator::SymplecticEuler, m.dampingTime(), kDefaultSafetyFactor, s.hTarget);
  s.before = slicedBlock(m, 40, 7);
  s.after = s.before;
  s.result = scaleMasses(s.after, m, s.cap, budgetFraction * s.before.totalMass());
  return s;
}

TEST(MassScaling, TheCapIsTheLargestOmegaWhoseOwnStepReachesTheTarget) {
  const Material m = clay();
  for (Integrator integrator : {Integrator::SymplecticEuler, Integrator::Imex, Integrator::Taylor2}) {
    const double tau = integrator == Integrator::Imex ? 0 : m.dampingTime();
    const double h = 1e-6;
    const double cap = omegaSqForStep(integrator, tau, 0.9, h);
    ASSERT_GT(cap, 0);
    // At the cap the own step reaches the target; 1e-6 above it it does not (the
    // bisection stops at 1e-9 of omega, and the step is continuous in omega).
    EXPECT_GE(0.9 * systemStableStep(integrator, std::sqrt(cap), tau), h);
    EXPECT_LT(0.9 * systemStableStep(integrator, std::sqrt(cap) * (1 + 1e-6), tau), h);
  }
}

TEST(MassScaling, SliversGetMassAndReachTheTargetWithMomentumKept) {
  // Budget unbounded here (these 40 random cuts need 2.2% of the mass): the budget has
  // its own test below.
  const Scaled s = scaleSlicedBlock(1.0);
  const Material m = clay();
  // Not vacuous: the cuts left elements far below the target, which scaling fixed.
  ASSERT_GT(maxOmegaSq(s.before), 4 * s.cap) << "the cuts left no sliver to scale";
  ASSERT_GT(s.result.elementsScaled, 0);
  ASSERT_FALSE(s.result.budgetExhausted);
  // Momentum to rounding: m v = (m + dm) v' node by node, summed over ~200 nodes.
  const Vec3 dp = momentum(s.after) - momentum(s.before);
  EXPECT_LE(dp.norm(), 1e-14 * momentumScale(s.before));
  // Kinetic energy never rises (each touched node's falls by m / (m + dm)); 1e-15
  // relative is the rounding of the sum.
  EXPECT_LE(kinetic(s.after), kinetic(s.before) * (1 + 1e-15));
  EXPECT_LT(kinetic(s.after), kinetic(s.before));
  // Every element's own step at least the target, within the rounding of s' = w^2 / cap.
  for (std::size_t e = 0; e < s.after.elementCount(); ++e) {
    const double own = kDefaultSafetyFactor * systemStableStep(Integrator::SymplecticEuler,
                                                               std::sqrt(s.after.omegaSqBound[e]), m.dampingTime());
    ASSERT_GE(own, s.hTarget * (1 - 1e-12)) << "element " << e;
    // A scaled element's stored bound is its exact one with its scaled mass; the others
    // keep an upper bound (the cheap one where remeshing left it).
    const double exact = elementOmegaSqBound(s.after.beta[e], s.after.volume[e], m) / s.after.elementMassScale(e);
    if (s.after.elementMassScale(e) > 1)
      ASSERT_NEAR(s.after.omegaSqBound[e], exact, 1e-12 * exact) << "element " << e;
    else
      ASSERT_GE(s.after.omegaSqBound[e], exact * (1 - 1e-12)) << "element " << e;
  }
  // The nodal masses are the scaled elements' lumped masses, and the physical mass is kept.
  MeshReference ref = referenceOf(s.before, m.density);
  ref.volumeFloor = 0;
  const std::vector<std::string> bad = checkMeshInvariants(s.after, ref);
  EXPECT_TRUE(bad.empty()) << bad.front();
  EXPECT_NEAR(s.after.totalMass() - s.before.totalMass(), s.result.addedMass, 1e-12 * s.before.totalMass());
  EXPECT_NEAR(s.after.addedMass(m), s.result.addedMass, 1e-12 * s.before.totalMass());
}

TEST(MassScaling, TheBudgetIsRespectedAndTheRestOfTheStepFallsEvenly) {
  const Scaled full = scaleSlicedBlock(1.0);
  ASSERT_FALSE(full.result.budgetExhausted);
  // A tenth of what the slivers need.
  const double budget = 0.1 * full.result.addedMass;
  const Material m = clay();
  TetMesh mesh = full.before;
  const MassScalingResult r = scaleMasses(mesh, m, full.cap, budget);
  EXPECT_TRUE(r.budgetExhausted);
  EXPECT_LE(r.addedMass, budget * (1 + 1e-12));
  EXPECT_GE(r.addedMass, budget * (1 - 1e-6));  // the common cap spends (nearly) all of it
  EXPECT_GT(maxOmegaSq(mesh), full.cap);          // the step is allowed to fall...
  EXPECT_LT(maxOmegaSq(mesh), maxOmegaSq(full.before));  // ...less far than without scaling
  // A second call has no budget left and changes nothing.
  const TetMesh again = mesh;
  const MassScalingResult r2 = scaleMasses(mesh, m, full.cap, 0.0);
  EXPECT_TRUE(r2.budgetExhausted);
  EXPECT_EQ(r2.elementsScaled, 0);
  EXPECT_EQ(mesh.mass, again.mass);
}

// A post-step stage that cuts the body at fixed steps, as a crack front does.
class ScheduledCuts : public PostStepStage {
public:
  ScheduledCuts(unsigned seed, int cutsPerRemesh) : seed_(seed), cutsPerRemesh_(cutsPerRemesh) {}
  void saveState(StateWriter& out, std::span<const Body>) const override { out.value(step_); }
  void loadState(StateReader& in, std::span<const Body>) override { in.value(step_); }
  std::string_view name() const override { return "scheduled_cuts"; }
  bool afterStep(std::span<Body> bodies, double) override {
    if (++step_ % 5 != 0 || step_ > 60) return false;
    rng_.seed(seed_ + step_);  // a function of the step alone: a resumed run cuts alike
    std::uniform_real_distribution<double> u(-1, 1);
    TetMesh& mesh = bodies[0].mesh;
    RemeshSettings settings;
    settings.minVolumeFraction = 0.1;  // the default guard
      bool changed = false;
    for (int k = 0; k < cutsPerRemesh_; ++k) {
      const int32_t node = std::uniform_int_distribution<int32_t>(0, int32_t(mesh.nodeCount()) - 1)(rng_);
      changed = splitNode(mesh, bodies[0].material, node, Vec3(u(rng_), u(rng_), u(rng_)).normalized(), settings)
                    .split ||
                changed;
    }
    return changed;
  }

private:
  std::mt19937 rng_;
  unsigned seed_;
  int cutsPerRemesh_;
  int step_ = 0;
};

struct CutWorld {
  World world;
  double firstStep = 0, smallestStep = 0;
};

void buildCutWorld(World& world, bool scaling, double budget, Integrator integrator) {
  Body body;
  body.name = "block";
  body.material = clay();
  body.mesh = slicedBlock(body.material, 0, 3);
  for (Vec3& v : body.mesh.velocity) v *= 0.01;
  world.bodies.push_back(std::move(body));
  world.gravity = Vec3::Zero();
  world.integrator = integrator;
  world.massScaling.enabled = scaling;
  world.massScaling.maxAddedMassFraction = budget;
  world.postStepStages.push_back(std::make_unique<ScheduledCuts>(11, 1));
  world.initialize();
}

CutWorld runCutWorld(bool scaling, double budget, Integrator integrator = Integrator::SymplecticEuler) {
  CutWorld c;
  buildCutWorld(c.world, scaling, budget, integrator);
  c.firstStep = c.smallestStep = c.world.timeStep();
  for (int k = 0; k < 110; ++k) {
    c.world.step();
    c.smallestStep = std::min(c.smallestStep, c.world.timeStep());
  }
  return c;
}

TEST(MassScaling, RemeshedSliversNoLongerCutTheWorldsStep) {
  const CutWorld off = runCutWorld(false, 0.01), on = runCutWorld(true, 0.01);  // the default budget
  EXPECT_EQ(off.firstStep, on.firstStep);  // nothing is scaled at the start
  // 12 random cuts (one every 5 steps) with the default 10% volume guard: measured, the
  // step falls to 0.29 of its first without scaling and stays at 0.5 with it, adding
  // 0.41% of the mass (within the default 1% budget).
  // Without scaling the slivers take the step below a third of its first ...
  EXPECT_LT(off.smallestStep, off.firstStep / 3);
  // ... with it the step stays at the target (half the first) or above: the elements are
  // capped at it and there is no contact here to take it lower; 1e-9 for rounding.
  EXPECT_GE(on.smallestStep, 0.5 * on.firstStep * (1 - 1e-9));
  EXPECT_EQ(on.world.massScalingTarget(), 0.5 * on.firstStep);
  EXPECT_GT(on.world.addedMass(), 0);
  EXPECT_LE(on.world.addedMassFraction(), 0.01 * (1 + 1e-12));
  EXPECT_EQ(off.world.addedMass(), 0);
  EXPECT_TRUE(on.world.massScalingWarning.empty()) << on.world.massScalingWarning;
}

// target_fraction above 1: the stiffest elements of the mesh as built get mass at the
// start, the added mass moving at the initial velocity, and the step starts at the target.
TEST(MassScaling, ATargetAboveTheFirstStepScalesTheStiffestElementsAtTheStart) {
  auto build = [](World& w, double fraction, double budget) {
    Body body;
    body.name = "block";
    body.material = clay();
    body.mesh = slicedBlock(body.material, 0, 3);  // jittered: its elements' bounds differ
    for (Vec3& v : body.mesh.velocity) v = Vec3(0.3, -0.1, 0.2);
    w.bodies.push_back(std::move(body));
    w.gravity = Vec3::Zero();
    w.massScaling.targetFraction = fraction;
    w.massScaling.maxAddedMassFraction = budget;
    w.initialize();
  };
  World plain, scaled, poor;
  build(plain, 1.0, 0.01);  // up to 1 nothing is scaled: the first step is the mesh's
  build(scaled, 2.0, 0.5);
  build(poor, 2.0, 0.0);  // no budget: the mesh's step, and the warning
  const double first = plain.timeStep();
  EXPECT_EQ(plain.addedMass(), 0);
  EXPECT_EQ(scaled.massScalingTarget(), 2.0 * first);
  // No contact or damping here, so the elements alone set the step; each scaled one sits
  // at the cap, whose own step is the target to omegaSqForStep's bisection (1e-9 of w).
  EXPECT_GE(scaled.timeStep(), 2.0 * first * (1 - 1e-8));
  EXPECT_LE(scaled.timeStep(), 2.0 * first * (1 + 1e-8));
  EXPECT_GT(scaled.addedMassFraction(), 0);
  EXPECT_LE(scaled.addedMassFraction(), 0.5);
  // The added mass is part of the initial condition: every node keeps the scene's velocity.
  for (const Vec3& v : scaled.bodies[0].mesh.velocity) EXPECT_EQ(v, Vec3(0.3, -0.1, 0.2));
  EXPECT_EQ(poor.timeStep(), first);
  EXPECT_EQ(poor.addedMass(), 0);
  EXPECT_FALSE(poor.massScalingWarning.empty());
}

TEST(MassScaling, ScaledRunsAreBitIdenticalForOneAndTwoThreads) {
  for (Integrator integrator : {Integrator::SymplecticEuler, Integrator::Imex}) {
    auto run = [&](int threads) {
      tbb::global_control control(tbb::global_control::max_allowed_parallelism, threads);
      return runCutWorld(true, 1.0, integrator).world.bodies[0].mesh;
    };
    const TetMesh one = run(1), two = run(2);
    ASSERT_GT(one.addedMass(clay()), 0);  // something was scaled
    ASSERT_EQ(one.elements, two.elements);
    EXPECT_EQ(one.massScale, two.massScale);
    EXPECT_EQ(one.mass, two.mass);
    EXPECT_EQ(0, std::memcmp(one.world.data(), two.world.data(), one.nodeCount() * sizeof(Vec3)));
    EXPECT_EQ(0, std::memcmp(one.velocity.data(), two.velocity.data(), one.nodeCount() * sizeof(Vec3)));
  }
}

// A checkpoint taken after the first scalings restores the mass scales: the resumed run
// ends in the same bits as the uninterrupted one.
TEST(MassScaling, ACheckpointRestoresTheScaledMasses) {
  World whole, first, resumed;
  for (World* w : {&whole, &first, &resumed}) buildCutWorld(*w, true, 1.0, Integrator::SymplecticEuler);
  for (int k = 0; k < 110; ++k) whole.step();
  for (int k = 0; k < 40; ++k) first.step();
  ASSERT_GT(first.addedMass(), 0);  // scaled before the checkpoint
  StateWriter out;
  first.saveState(out);
  StateReader in(out.bytes(), "test");
  resumed.loadState(in);
  for (int k = 40; k < 110; ++k) resumed.step();
  const TetMesh &a = whole.bodies[0].mesh, &b = resumed.bodies[0].mesh;
  ASSERT_EQ(a.elements, b.elements);
  EXPECT_EQ(a.massScale, b.massScale);
  EXPECT_EQ(a.mass, b.mass);
  EXPECT_EQ(0, std::memcmp(a.velocity.data(), b.velocity.data(), a.nodeCount() * sizeof(Vec3)));
  EXPECT_EQ(whole.timeStep(), resumed.timeStep());
}

}  // namespace
}  // namespace fracture::sim
