// The implicit-explicit integrator (sim/implicit_viscosity.hpp): the damping operator's
// symmetry and definiteness, the solve's residual, agreement with symplectic Euler at a
// small step, energy that never rises, thread-count independence, convergence order.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>

#include "sim/fixed_region.hpp"
#include "sim/time_step.hpp"
#include "sim/world.hpp"
#include "support/box_mesh.hpp"
#include "support/one_body_world.hpp"

using namespace fracture;
using sim::Vec3;

namespace {

// Table 1's clay (bowls): damping time psi / mu = phi / lambda = 1e-4 s.
sim::Material clay() {
  sim::Material m;
  m.name = "clay";
  m.lambda = 2.65e6, m.mu = 3.97e6, m.phi = 264, m.psi = 397, m.density = 1013;
  return m;
}

sim::World worldWith(sim::TetMesh mesh, const sim::Material& m, sim::Integrator integrator,
                     Vec3 gravity = Vec3::Zero()) {
  sim::World w = test::oneBodyWorld(std::move(mesh), m, gravity);
  w.integrator = integrator;
  return w;
}

std::vector<Vec3> randomField(std::size_t n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Vec3> v(n);
  for (auto& x : v) x = Vec3(u(rng), u(rng), u(rng));
  return v;
}

double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i].dot(b[i]);
  return s;
}

// A deformed clay block: 6 x 3 x 3 cubes, positions perturbed by 1% of a cube.
sim::TetMesh deformedBlock(const sim::Material& m, unsigned seed = 3) {
  sim::TetMesh mesh = test::boxMesh(6, 3, 3, Vec3(0.12, 0.06, 0.06), m);
  const auto d = randomField(mesh.nodeCount(), seed, 2e-4);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += d[n];
  return mesh;
}

// A clamped-free bar (damped_bar.yaml's, 1 m x 0.1 m x 0.1 m, 20 x 2 x 2 cubes) in its
// first axial mode shape, tip amplitude 1e-4 m.
sim::TetMesh bar(const sim::Material& m) {
  sim::TetMesh mesh = test::boxMesh(20, 2, 2, Vec3(1.0, 0.1, 0.1), m);
  sim::FixedRegion clamp;
  clamp.kind = sim::FixedRegion::Kind::BelowPlane;
  clamp.planeNormal = Vec3::UnitX();
  clamp.planeOffset = 1e-9;
  sim::fixNodes(mesh, clamp);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    mesh.world[n].x() += 1e-4 * std::sin(M_PI * mesh.material[n].x() / 2);
  return mesh;
}

std::size_t tipNode(const sim::TetMesh& mesh) {
  std::size_t tip = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    if (mesh.material[n].x() > mesh.material[tip].x()) tip = n;
  return tip;
}

// Tip displacement of the bar at time T, stepping with `step` (0: the automatic one).
double barTipAt(sim::Integrator integrator, double step, double T, const sim::Material& m) {
  sim::World w = worldWith(bar(m), m, integrator);
  w.requestedStep = step;
  w.initialize();
  w.advanceTo(T);
  const std::size_t tip = tipNode(w.bodies[0].mesh);
  return w.bodies[0].mesh.world[tip].x() - w.bodies[0].mesh.material[tip].x();
}

// The bar's tip after T stepped by hand with the imex step of World::integrateImex
// (sim/world.cpp: force pass, solve, v += dv, x += h v): `steps` steps of T / steps,
// solved to tolerance tol; `coldStart` forgets the warm start before every solve, and
// `iterations` (if given) receives the conjugate-gradient iterations of all steps.
double barTipByHand(const sim::Material& m, long steps, double T, double tol, bool coldStart = false,
                    long* iterations = nullptr) {
  const double h = T / double(steps);
  sim::TetMesh mesh = bar(m);
  sim::ForceScratch scratch;
  sim::ViscousSolveScratch ws;
  std::vector<Vec3> f, hf(mesh.nodeCount()), dv;
  for (long i = 0; i < steps; ++i) {
    f.assign(mesh.nodeCount(), Vec3::Zero());
    sim::addInternalForces(mesh, m, scratch, f);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) hf[n] = h * f[n];
    if (coldStart) ws.history.clear();
    const sim::ViscousSolve s = sim::solveViscousStep(mesh, m, h, hf, scratch, ws, dv, tol);
    if (!s.converged) return NAN;
    if (iterations) *iterations += s.iterations;
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
      if (mesh.fixed[n]) continue;
      mesh.velocity[n] += dv[n];
      mesh.world[n] += h * mesh.velocity[n];
    }
  }
  const std::size_t tip = tipNode(mesh);
  return mesh.world[tip].x() - mesh.material[tip].x();
}

}  // namespace

TEST(ImexDamping, OperatorIsSymmetricPositiveSemidefiniteAndSparesRigidRotation) {
  const sim::Material m = clay();
  const sim::TetMesh mesh = deformedBlock(m);
  sim::ForceScratch scratch;
  const std::size_t nn = mesh.nodeCount();
  const auto p = randomField(nn, 7, 1.0), q = randomField(nn, 8, 1.0);
  auto applyD = [&](const std::vector<Vec3>& v) {
    std::vector<Vec3> f(nn, Vec3::Zero());
    sim::addViscousForces(mesh, m, v, scratch, f);
    for (auto& x : f) x = -x;  // D v = -f_visc(v)
    return f;
  };
  const auto Dp = applyD(p), Dq = applyD(q);
  // Symmetric: p.Dq = q.Dp to rounding (sums of ~1e4 terms of either sign: 1e-12 relative).
  EXPECT_NEAR(dot(p, Dq), dot(q, Dp), 1e-12 * std::sqrt(dot(p, Dp) * dot(q, Dq)));
  // p.Dp is the Rayleigh dissipation sum vol (phi tr(Edot)^2 + 2 psi Edot:Edot) >= 0,
  // computed here element by element from its definition.
  double dissipation = 0;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e) {
    const sim::Mat3 F = sim::deformationGradient(mesh, e);
    sim::Mat3 Fdot = sim::Mat3::Zero();
    for (int c = 0; c < 4; ++c) Fdot += p[mesh.elements[e][c]] * mesh.beta[e].row(c);
    const sim::Mat3 r = F.transpose() * Fdot, edot = 0.5 * (r + r.transpose());
    dissipation += mesh.volume[e] * (m.phi * edot.trace() * edot.trace() + 2 * m.psi * edot.squaredNorm());
  }
  EXPECT_GT(dissipation, 0);
  EXPECT_NEAR(dot(p, Dp), dissipation, 1e-12 * dissipation);
  // A rigid rotation of the deformed body, v = w x x: F^T W F is skew, Edot = 0.
  std::vector<Vec3> spin(nn);
  for (std::size_t n = 0; n < nn; ++n) spin[n] = Vec3(0.3, -1.0, 0.7).cross(mesh.world[n]);
  const auto Dspin = applyD(spin);
  double spinForce = 0, randomForce = 0;
  for (std::size_t n = 0; n < nn; ++n) spinForce += Dspin[n].squaredNorm(), randomForce += Dp[n].squaredNorm();
  // |D spin| against |D p| for a field of the same size (|spin| ~ 0.1 m/s): rounding only.
  EXPECT_LT(std::sqrt(spinForce), 1e-12 * std::sqrt(randomForce));
}

TEST(ImexDamping, SolveMeetsItsToleranceOnTheTrueResidual) {
  const sim::Material m = clay();
  sim::TetMesh mesh = deformedBlock(m);
  mesh.fixed[0] = mesh.fixed[1] = 1;
  sim::ForceScratch scratch;
  sim::ViscousSolveScratch ws;
  const std::size_t nn = mesh.nodeCount();
  const auto hf = randomField(nn, 11, 1e-3);
  const double h = 3e-6;  // s: the bowls' imex step (this coarser block's own is 9e-5 s)
  std::vector<Vec3> dv;
  const sim::ViscousSolve s = sim::solveViscousStep(mesh, m, h, hf, scratch, ws, dv);
  ASSERT_TRUE(s.converged);
  EXPECT_LE(s.residual, sim::kViscousSolveTolerance);
  EXPECT_GT(s.iterations, 1);
  EXPECT_EQ(dv[0], Vec3::Zero());
  EXPECT_EQ(dv[1], Vec3::Zero());
  // The true residual b - (M + h D) dv on free nodes, in the M^-1 norm, recomputed here:
  // the recursively updated residual of CG drifts from it by rounding only (1e-13 here).
  std::vector<Vec3> f(nn, Vec3::Zero());
  sim::addViscousForces(mesh, m, dv, scratch, f);
  double r2 = 0, b2 = 0;
  for (std::size_t n = 2; n < nn; ++n) {
    const Vec3 r = hf[n] - (mesh.mass[n] * dv[n] - h * f[n]);
    r2 += r.squaredNorm() / mesh.mass[n];
    b2 += hf[n].squaredNorm() / mesh.mass[n];
  }
  EXPECT_LE(std::sqrt(r2 / b2), 2 * sim::kViscousSolveTolerance);
}

// The warm start extrapolates the last three answers with a quadratic in the step count
// (sim/implicit_viscosity.cpp). The system here is fixed (same mesh, same h), so for a
// right-hand side quadratic in k the answer is quadratic in k too: from the fourth solve
// on the start is the answer, to the earlier solves' error (1e-13 asked, times the
// extrapolation's weights 3 + 3 + 1) far under the tolerance, and no iteration is needed.
// A cold start (fresh scratch) of the same fourth system needs many.
TEST(ImexDamping, WarmStartPredictsAnAnswerQuadraticInTheStepCount) {
  const sim::Material m = clay();
  sim::TetMesh mesh = deformedBlock(m);
  mesh.fixed[0] = 1;
  const std::size_t nn = mesh.nodeCount();
  const double h = 3e-6;
  const auto a = randomField(nn, 21, 1e-3), b = randomField(nn, 22, 1e-4), c = randomField(nn, 23, 1e-5);
  auto rhs = [&](double k) {
    std::vector<Vec3> hf(nn);
    for (std::size_t n = 0; n < nn; ++n) hf[n] = a[n] + k * b[n] + k * k * c[n];
    return hf;
  };
  sim::ForceScratch scratch;
  sim::ViscousSolveScratch ws;
  std::vector<Vec3> dv;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(sim::solveViscousStep(mesh, m, h, rhs(k), scratch, ws, dv, 1e-13).converged);
  const sim::ViscousSolve warm = sim::solveViscousStep(mesh, m, h, rhs(3), scratch, ws, dv);
  EXPECT_TRUE(warm.converged);
  EXPECT_EQ(warm.iterations, 0);
  EXPECT_LE(warm.residual, 1e-12);  // 7e-13 from the weights, rounding on top (measured 1.0e-13)
  EXPECT_EQ(dv[0], Vec3::Zero());

  sim::ForceScratch coldScratch;
  sim::ViscousSolveScratch cold;
  std::vector<Vec3> dvCold;
  const sim::ViscousSolve fresh = sim::solveViscousStep(mesh, m, h, rhs(3), coldScratch, cold, dvCold);
  EXPECT_GT(fresh.iterations, 3);
  // Both answers within the tolerance of the true one, so of each other: |e|_M <= tol |b|_{M^-1}.
  double e2 = 0, b2 = 0;
  const auto hf3 = rhs(3);
  for (std::size_t n = 1; n < nn; ++n) {
    e2 += mesh.mass[n] * (dv[n] - dvCold[n]).squaredNorm();
    b2 += hf3[n].squaredNorm() / mesh.mass[n];
  }
  EXPECT_LE(std::sqrt(e2 / b2), 2 * sim::kViscousSolveTolerance);
}

// One node chattering at the step's frequency does not spoil the start of the rest. A
// chip that a contact's damper or friction holds at its cap can change the sign of its
// velocity change every step; the quadratic through answers +a, -a, +a (the latest last)
// gives 7a where -a comes, and on glass_slab.yaml one such 0.25 g chip made the whole
// start worse than 0 on almost every step of the second half. Here the deformed block's
// right-hand side drifts by 0.1% a step (a quadratic in the step count), and at one
// corner node a part ten times the rest there flips sign every step; six solves follow
// three exact ones. Each node takes the prediction that foresaw its latest answer best
// (implicit_viscosity.cpp): measured 36 iterations in all against 66 cold. The nodes
// around the chip, which see both its chatter and the drift, keep some. Extrapolating
// every node alike made every start worse than 0 and took exactly the cold 66 (also at
// h = 3e-6 and 1e-3: 24 and 183, against 12 and 104 now). Asserted: under 3/4 of the
// cold iterations (between the 0.55 measured and the 1 of dropping every start), and
// each answer within the tolerance of the cold one.
TEST(ImexDamping, WarmStartFollowsANodeThatChattersEveryStep) {
  const sim::Material m = clay();
  sim::TetMesh mesh = deformedBlock(m);
  mesh.fixed[0] = 1;
  const std::size_t nn = mesh.nodeCount(), chip = nn - 1;
  const double h = 1e-4;  // a cold solve takes 11 iterations
  const auto a = randomField(nn, 21, 1e-3), b = randomField(nn, 22, 1e-6), c = randomField(nn, 23, 1e-7);
  const Vec3 chatter = 10 * a[chip];
  auto rhs = [&](int k) {
    std::vector<Vec3> hf(nn);
    for (std::size_t n = 0; n < nn; ++n) hf[n] = a[n] + k * b[n] + k * k * c[n];
    hf[chip] += (k % 2 ? -1.0 : 1.0) * chatter;
    return hf;
  };
  sim::ForceScratch scratch;
  sim::ViscousSolveScratch ws;
  std::vector<Vec3> dv;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(sim::solveViscousStep(mesh, m, h, rhs(k), scratch, ws, dv, 1e-13).converged);
  long warmIterations = 0, coldIterations = 0;
  for (int k = 3; k < 9; ++k) {
    const auto hf = rhs(k);
    const sim::ViscousSolve warm = sim::solveViscousStep(mesh, m, h, hf, scratch, ws, dv);
    sim::ForceScratch coldScratch;
    sim::ViscousSolveScratch cold;
    std::vector<Vec3> dvCold;
    const sim::ViscousSolve fresh = sim::solveViscousStep(mesh, m, h, hf, coldScratch, cold, dvCold);
    ASSERT_TRUE(warm.converged && fresh.converged);
    warmIterations += warm.iterations;
    coldIterations += fresh.iterations;
    // Both within the tolerance of the true answer: |e|_M <= 2 tol |b|_{M^-1}.
    double e2 = 0, b2 = 0;
    for (std::size_t n = 1; n < nn; ++n) {
      e2 += mesh.mass[n] * (dv[n] - dvCold[n]).squaredNorm();
      b2 += hf[n].squaredNorm() / mesh.mass[n];
    }
    EXPECT_LE(std::sqrt(e2), 2 * sim::kViscousSolveTolerance * std::sqrt(b2)) << k;
  }
  std::printf("chattering node: %ld iterations warm, %ld cold\n", warmIterations, coldIterations);
  EXPECT_LT(4 * warmIterations, 3 * coldIterations);
}

// A start worse than 0 (here the last answer of a system whose right-hand side flipped
// sign) is dropped: the solve starts from 0 and takes the cold start's iterations.
TEST(ImexDamping, WarmStartWorseThanZeroIsDropped) {
  const sim::Material m = clay();
  const sim::TetMesh mesh = deformedBlock(m);
  const std::size_t nn = mesh.nodeCount();
  const double h = 3e-6;
  auto hf = randomField(nn, 11, 1e-3);
  sim::ForceScratch scratch;
  sim::ViscousSolveScratch ws;
  std::vector<Vec3> dv;
  ASSERT_TRUE(sim::solveViscousStep(mesh, m, h, hf, scratch, ws, dv).converged);
  for (auto& x : hf) x = -x;
  const sim::ViscousSolve flipped = sim::solveViscousStep(mesh, m, h, hf, scratch, ws, dv);
  sim::ForceScratch coldScratch;
  sim::ViscousSolveScratch cold;
  std::vector<Vec3> dvCold;
  const sim::ViscousSolve fresh = sim::solveViscousStep(mesh, m, h, hf, coldScratch, cold, dvCold);
  EXPECT_TRUE(flipped.converged);
  EXPECT_EQ(flipped.iterations, fresh.iterations);
  for (std::size_t n = 0; n < nn; ++n) EXPECT_EQ(dv[n], dvCold[n]) << n;
}

// On a whole run the warm start cuts the iterations and leaves the motion within the
// solve's own tolerance: the clamped clay bar over 400 imex steps of 2e-5 s, stepped as
// World::integrateImex does (barTipByHand), once with the warm start and once with it
// forgotten before every solve (a cold start each step). The tip starts 1e-4 m out and
// is 3.4e-5 m out at the end; both runs are within tolerance of the exact solve at
// every step (1e-6 of its velocity change in the kinetic-energy norm), so the tips
// differ by that order: under 1e-6 of the tip's displacement (measured 6e-10 of it, with
// 644 iterations against 1,600).
TEST(Imex, WarmStartCutsTheIterationsAndKeepsTheMotion) {
  const sim::Material m = clay();
  const long steps = 400;
  const double T = steps * 2e-5;
  long warmIterations = 0, coldIterations = 0;
  const double warm = barTipByHand(m, steps, T, sim::kViscousSolveTolerance, false, &warmIterations);
  const double cold = barTipByHand(m, steps, T, sim::kViscousSolveTolerance, true, &coldIterations);
  ASSERT_TRUE(std::isfinite(warm) && std::isfinite(cold));
  EXPECT_LT(double(warmIterations), 0.7 * double(coldIterations));
  EXPECT_NEAR(warm, cold, sim::kViscousSolveTolerance * std::abs(cold));
}

TEST(ImexDamping, SolveReportsFailureWhenItRunsOutOfIterations) {
  // Two iterations cannot reach the tolerance (1e-6) on this system: the solve
  // must say so (World then stops the run through the stability monitor).
  const sim::Material m = clay();
  const sim::TetMesh mesh = deformedBlock(m);
  sim::ForceScratch scratch;
  sim::ViscousSolveScratch ws;
  std::vector<Vec3> dv;
  const sim::ViscousSolve s = sim::solveViscousStep(mesh, m, 3e-6, randomField(mesh.nodeCount(), 11, 1e-3), scratch,
                                                    ws, dv, sim::kViscousSolveTolerance, 2);
  EXPECT_FALSE(s.converged);
  EXPECT_EQ(s.iterations, 2);
  EXPECT_GT(s.residual, sim::kViscousSolveTolerance);
}

TEST(Imex, ResidualBelowToleranceEveryStepAndFixedNodesStay) {
  const sim::Material m = clay();
  sim::TetMesh mesh = deformedBlock(m);
  sim::FixedRegion clamp;
  clamp.kind = sim::FixedRegion::Kind::BelowPlane;
  clamp.planeNormal = Vec3::UnitX();
  clamp.planeOffset = 1e-9;
  sim::fixNodes(mesh, clamp);
  sim::World w = worldWith(std::move(mesh), m, sim::Integrator::Imex, Vec3(0, 0, -9.81));
  w.initialize();
  const auto start = w.bodies[0].mesh.world;
  for (int i = 0; i < 300; ++i) {
    w.step();
    const sim::ViscousSolve s = w.lastViscousSolve(0);
    ASSERT_TRUE(s.converged) << "step " << i;
    ASSERT_LE(s.residual, sim::kViscousSolveTolerance) << "step " << i;
    ASSERT_GE(s.iterations, 1) << "step " << i;
  }
  const sim::TetMesh& out = w.bodies[0].mesh;
  std::size_t fixedCount = 0;
  for (std::size_t n = 0; n < out.nodeCount(); ++n) {
    if (!out.fixed[n]) continue;
    ++fixedCount;
    EXPECT_EQ(out.world[n], start[n]);
  }
  EXPECT_GT(fixedCount, 0u);
}

TEST(Imex, StepIsTheUndampedElasticBound) {
  // Symplectic Euler's step is cut by the clay's viscosity (stiffness-proportional
  // damping time 1e-4 s); imex's is 2 / omega_max, as undamped. On this coarse block
  // (2 cm cubes, omega_max 2e4 / s, omega tau = 2) the cut is 2.4x; on the bowls' finer
  // mesh it is 23x (README).
  const sim::Material m = clay();
  sim::World se = worldWith(deformedBlock(m), m, sim::Integrator::SymplecticEuler);
  sim::World im = worldWith(deformedBlock(m), m, sim::Integrator::Imex);
  se.initialize(), im.initialize();
  const sim::StepBound b = im.stableStepBound();
  EXPECT_NEAR(b.step, 2 / b.omegaMax, 1e-9 * b.step);
  EXPECT_GT(im.timeStep(), 2 * se.timeStep());
}

// A source of stiffness and damping with fixed bounds, to see them in the step bound.
struct FixedBoundForce : sim::ExternalForce {
  double omegaSq = 0, rate = 0;
  std::string_view name() const override { return "fixed"; }
  void addForces(std::span<const sim::Body>, double, sim::NodeForces&) override {}
  void addNodeOmegaSq(const sim::Body&, std::vector<double>& rows) const override {
    for (double& r : rows) r += omegaSq;
  }
  double dampingRateBound(const sim::Body&) const override { return rate; }
};

TEST(Imex, StepBoundTermsAreWhatTheBoundAdds) {
  // `fracture check` prints stepBoundTerms as what sets the step; the bound must be
  // made of exactly those terms: omega_max^2 their sum (to rounding), the elements'
  // term the stiffest element's bound (the same contact rows at every node: the
  // stiffest element's corner binds), and a contact damper's rate in the damping time.
  const sim::Material m = clay();
  sim::World w = worldWith(deformedBlock(m), m, sim::Integrator::Imex);
  auto contact = std::make_unique<FixedBoundForce>();
  FixedBoundForce& c = *contact;
  w.externalForces.push_back(std::move(contact));
  w.initialize();
  const double elements = *std::max_element(w.bodies[0].mesh.omegaSqBound.begin(), w.bodies[0].mesh.omegaSqBound.end());
  c.omegaSq = 3 * elements, c.rate = 0.1 * std::sqrt(elements);
  const auto terms = w.stepBoundTerms(0);
  ASSERT_EQ(terms.size(), 2u);
  EXPECT_EQ(terms[0].name, "elements");
  // To the rounding of the sum at each node (an ulp of 4 E on either side), by which a
  // corner of an element nearly as stiff may bind instead.
  EXPECT_NEAR(terms[0].omegaSq, elements, 2 * std::numeric_limits<double>::epsilon() * 4 * elements);
  EXPECT_EQ(terms[0].largest, elements);
  EXPECT_EQ(terms[1].name, "fixed");
  EXPECT_EQ(terms[1].omegaSq, c.omegaSq);
  EXPECT_EQ(terms[1].dampingRate, c.rate);
  const sim::StepBound b = w.stableStepBound();
  EXPECT_NEAR(b.omegaMax * b.omegaMax, 4 * elements, 1e-12 * elements);
  EXPECT_NEAR(b.dampingTime, c.rate / (4 * elements), 1e-12 * b.dampingTime);
  // The contact term quadruples omega^2: the undamped-like step halves (2 / omega).
  EXPECT_NEAR(b.step, sim::systemStableStep(sim::Integrator::Imex, b.omegaMax, b.dampingTime), 1e-15);
  EXPECT_LT(b.step, 2 / std::sqrt(4 * elements));
}

TEST(Imex, MatchesSymplecticEulerAtASmallStepOnTheDampedBar) {
  // damped_bar.yaml's bar (E 1e6, nu 0, psi 100: damping time 2e-4 s) after one period
  // of its first mode (4 L / c = 0.1265 s). Symplectic Euler at a tenth of its step is
  // the reference. Imex at its own step (5.5x symplectic Euler's automatic one) differs
  // by its first-order error in the damping of the first mode (rate w^2 tau = 0.49 / s,
  // shifted by h / 2 per step: ~h c / 2 = 1e-5 relative) plus the phase error
  // (w h)^2 / 24 of the mode (~1e-7): 1e-3 of the amplitude covers both with room.
  sim::Material m = test::testMaterial(1e6, 0, 1000);
  m.psi = 100;
  const double T = 4.0 / std::sqrt(1e6 / 1000.0);
  sim::World probe = worldWith(bar(m), m, sim::Integrator::SymplecticEuler);
  probe.initialize();
  const double reference = barTipAt(sim::Integrator::SymplecticEuler, 0.1 * probe.timeStep(), T, m);
  const double imex = barTipAt(sim::Integrator::Imex, 0, T, m);
  EXPECT_GT(std::abs(reference), 0.5e-4);  // still near the amplitude after one period
  EXPECT_NEAR(imex, reference, 1e-3 * 1e-4);
}

TEST(Imex, TotalEnergyNeverRisesWithViscosity) {
  // For a linear system the imex step changes E = 1/2 v.M v + U by
  //   -1/2 |dv|_M^2 + h^2/2 v+.K v+ - h v+.D v+
  // which is <= 0 when D >= (h / 2) K: stiffness-proportional damping with damping time
  // tau >= h / 2. Clay has tau = 1e-4 s, 30x the step (3e-6 s). A deformed block at 0.3%
  // strain (close to linear), free, no gravity, no external work: E may not rise by more
  // than rounding and the solve's error -v'.r (implicit_viscosity.hpp: at most 1e-6 of
  // |v'|_M |h M^-1 f|_M), far below the step's dissipation h v'.D v' here, so E falls
  // at every step and the largest rise is rounding's (1e-12 of E).
  const sim::Material m = clay();
  sim::TetMesh mesh = deformedBlock(m, 5);
  mesh.velocity = randomField(mesh.nodeCount(), 6, 0.05);
  sim::World w = worldWith(std::move(mesh), m, sim::Integrator::Imex);
  w.initialize();
  ASSERT_GT(20 * w.timeStep(), 1e-4 / 2);  // the step is far above symplectic Euler's
  double prev = w.energies().total(), maxRise = 0;
  const double start = prev;
  for (int i = 0; i < 2000; ++i) {
    w.step();
    const double e = w.energies().total();
    maxRise = std::max(maxRise, (e - prev) / start);
    prev = e;
  }
  EXPECT_LT(maxRise, 1e-12);
  EXPECT_LT(prev, 0.5 * start);  // and it does dissipate
}

TEST(Imex, OneAndTwoThreadsGiveIdenticalBits) {
  auto run = [](int threads) {
    const sim::Material m = clay();
    sim::TetMesh mesh = test::boxMesh(10, 6, 6, Vec3(0.2, 0.12, 0.12), m);  // 2160 elements, 539 nodes
    mesh.velocity = randomField(mesh.nodeCount(), 9, 0.1);
    sim::World w = worldWith(std::move(mesh), m, sim::Integrator::Imex, Vec3(0, 0, -9.81));
    tbb::task_arena arena(threads);
    arena.execute([&] {
      w.initialize();
      for (int i = 0; i < 200; ++i) w.step();
    });
    return std::make_pair(w.bodies[0].mesh.world, w.viscousIterations);
  };
  const auto a = run(1), b = run(2);
  ASSERT_EQ(a.first.size(), b.first.size());
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(0, std::memcmp(a.first.data(), b.first.data(), a.first.size() * sizeof(Vec3)));
}

TEST(Imex, FirstOrderInTheStepAgainstAFineExplicitReference) {
  // Clay bar (Table 1's viscosity: first mode damping ratio ~0.8%) after 1.5 periods.
  // Reference: symplectic Euler at a hundredth of its (viscosity-bound) automatic step
  // (at a tenth, the reference's own error bent the measured slope). Imex at 1, 1/2,
  // 1/4 and 1/8 of its automatic step: the damping force is taken at the end of the step
  // while the elastic one is at the start, an O(h) shift, so the error falls as h^1.
  // Measured: errors 2.37e-8, 1.65e-8, 8.30e-9, 4.18e-9 m, each of the last two
  // halvings halves it (order 0.99); the coarsest step is pre-asymptotic, so the order
  // is fitted on the three finest, and 0.9-1.15 asks for first order, not second.
  const sim::Material m = clay();
  sim::World probe = worldWith(bar(m), m, sim::Integrator::Imex);
  sim::World se = worldWith(bar(m), m, sim::Integrator::SymplecticEuler);
  probe.initialize(), se.initialize();
  const double c = std::sqrt(m.youngsModulus() / m.density), T = 1.5 * 4.0 / c;
  const double reference = barTipAt(sim::Integrator::SymplecticEuler, 0.01 * se.timeStep(), T, m);
  std::vector<double> logStep, logError;
  for (double f : {0.5, 0.25, 0.125}) {
    const double h = f * probe.timeStep();
    logStep.push_back(std::log(h));
    logError.push_back(std::log(std::abs(barTipAt(sim::Integrator::Imex, h, T, m) - reference)));
  }
  // Least-squares slope of log error against log step.
  const double mx = (logStep[0] + logStep[1] + logStep[2]) / 3, my = (logError[0] + logError[1] + logError[2]) / 3;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) sxy += (logStep[i] - mx) * (logError[i] - my), sxx += (logStep[i] - mx) * (logStep[i] - mx);
  const double order = sxy / sxx;
  EXPECT_GT(order, 0.9);
  EXPECT_LT(order, 1.15);
}

TEST(Imex, SolveToleranceIsFarBelowTheStepsOwnError) {
  // The stopping rule (implicit_viscosity.hpp) claims the solve's error is under 1/1000
  // of the step's own first-order error. On the clamped clay bar after 1.5 periods of
  // its first mode: the tip at the default tolerance against a solve to 1e-12 (near
  // rounding) moves by less than 1e-3 of what halving the step moves it (the step's
  // first-order truncation error). Measured: 1.58e-11 m against 1.89e-8 m (8.3e-4 of
  // it), so a tolerance looser than about 1.2e-6 fails here.
  const sim::Material m = clay();
  sim::World probe = worldWith(bar(m), m, sim::Integrator::Imex);
  probe.initialize();
  const double c = std::sqrt(m.youngsModulus() / m.density), T = 1.5 * 4.0 / c;
  const long n = std::lround(std::ceil(T / probe.timeStep()));  // the automatic step or just below
  const double tight = barTipByHand(m, n, T, 1e-12), loose = barTipByHand(m, n, T, sim::kViscousSolveTolerance);
  const double halfStep = barTipByHand(m, 2 * n, T, 1e-12);
  ASSERT_TRUE(std::isfinite(tight) && std::isfinite(loose) && std::isfinite(halfStep));
  EXPECT_GT(std::abs(halfStep - tight), 1e-9);  // the step's error is resolved
  EXPECT_LT(std::abs(loose - tight), 1e-3 * std::abs(halfStep - tight));
}
