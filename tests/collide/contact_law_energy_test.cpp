// Energy and momentum of the potential contact law (collide/contact_law.hpp) in running
// worlds: undamped, frictionless, inviscid bodies at the automatic step for 1e5 steps.
// Symplectic Euler on a conservative system keeps a shadow energy within O(h omega) of
// the true one, so the total energy (kinetic + elastic + contact + gravity) should only
// oscillate; the issue bounds it at 0.5% of the start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "collide/contact_scenes.hpp"
#include "collide/ground_contact.hpp"
#include "collide/tet_contact.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;
using testing::blockBody;

constexpr int kSteps = 100000;

sim::Material elastic() {
  sim::Material m = test::testMaterial(1e6, 0.3, 1000);
  m.psi = 0;  // no viscosity: nothing in the world dissipates
  return m;
}

// Ground and body-body contact under `law` without damping (frictionless by default),
// then the world initialised: the runs below must conserve energy.
void addUndampedContact(sim::World& w, ContactLaw law, sim::ContactBound bound) {
  GroundSettings g;
  g.law = law;
  g.damping = 0;
  g.restitution = 1;
  w.externalForces.push_back(std::make_unique<GroundContact>(g));
  TetContactSettings c;
  c.law = law;
  c.damping = 0;
  c.restitution = 1;
  w.externalForces.push_back(std::make_unique<TetContact>(c));
  w.contactBound = bound;
  w.initialize();
}

// Block B (2x2x2 cubes, 5 cm) resting on the ground, block A dropped onto it from 2 cm
// above, a little off centre and turning: both bounce on each other and B on the ground
// for the whole run.
sim::World stackedBlocks(ContactLaw law, sim::ContactBound bound = sim::ContactBound::Everywhere) {
  sim::World w;
  w.gravity = Vec3(0, 0, -9.81);
  const Vec3 size(0.05, 0.05, 0.05);
  w.bodies.push_back(blockBody("b", 2, 2, 2, size, elastic(), Vec3(0, 0, 1e-4)));
  w.bodies.push_back(blockBody("a", 2, 2, 2, size, elastic(), Vec3(0.01, 0.005, 0.07), Vec3(0, 0, -0.5),
                               Eigen::AngleAxisd(0.2, Vec3(1, 1, 0).normalized()).toRotationMatrix()));
  addUndampedContact(w, law, bound);
  return w;
}

// One breakable body in two pieces (a block cut at mid-height: two 2x2x1 slabs, their
// nodes not shared), the upper pressed onto the lower at 0.5 m/s, on the ground: the
// pieces are fragments of one body, so this is self contact (Self::Breakable), the path
// a fractured body takes.
sim::World cutBlock(ContactLaw law, sim::ContactBound bound = sim::ContactBound::Everywhere) {
  sim::Material mat = elastic();
  mat.toughness = 1e9;  // breakable (fragment contact on) but no fracture stage runs
  sim::Body body;
  body.name = "cut";
  body.material = mat;
  const Vec3 size(0.05, 0.05, 0.025);
  for (int piece = 0; piece < 2; ++piece) {
    const sim::TetMesh slab = sim::structuredBox(2, 2, 1, size);
    const int32_t first = static_cast<int32_t>(body.mesh.nodeCount());
    const Vec3 at(0, 0, 1e-4 + piece * (0.025 + 1e-4));
    for (const Vec3& x : slab.material) body.mesh.addNode(x + at);
    for (sim::Tet t : slab.elements) {
      for (int32_t& n : t) n += first;
      body.mesh.elements.push_back(t);
    }
  }
  body.mesh.initialize(mat);
  for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n)
    if (body.mesh.world[n].z() > 0.026) body.mesh.velocity[n] = Vec3(0, 0, -0.5);
  sim::World w;
  w.gravity = Vec3(0, 0, -9.81);
  w.bodies.push_back(std::move(body));
  addUndampedContact(w, law, bound);
  return w;
}

// Relative to the starting total E0 (gravity measured from the ground, so E0 is the
// energy the bodies have above lying on it).
// Two measures of the total energy E over the steps:
//  - `peak` pairs each step's positions x_{n+1} with its velocities v_{n+1}, as
//    World::energies does. Symplectic Euler's velocities live at half steps (leapfrog:
//    v_{n+1} = v_{n+1/2}), so this mixes two instants and oscillates by order h omega of
//    the contact energy at every impact.
//  - `instantPeak` takes the energy at one instant t_n: the potential energies at x_n
//    and the kinetic energy at the leapfrog's synchronized velocity (v_{n-1/2} +
//    v_{n+1/2}) / 2, second-order accurate. This is the total energy the issue bounds.
struct Drift {
  double peak = 0;         // max |E - E0| / E0 over the steps
  double instantPeak = 0;  // max |E(t_n) - E0| / E0, at one instant
  double drift = 0;        // max |mean of E over a window of kWindow steps - E0| / E0
  long long touching = 0;  // steps with body-body contact
  double longest = 0;      // the longest step taken, s
};
// About 0.08 s, a few impacts: symplectic Euler's energy error at an impact is an
// oscillation of order h omega times the contact energy, which returns once the bodies
// part; a window mean filters it and leaves the drift.
constexpr int kWindow = 1000;

Drift run(sim::World& w) {
  const double e0 = w.energies().total();
  Drift d;
  const auto& contact = static_cast<const TetContact&>(*w.externalForces[1]);
  double window = 0;
  for (int i = 1; i <= kSteps; ++i) {
    const sim::Energies before = w.energies();  // potential energies at x_n
    std::vector<std::vector<Vec3>> halfBefore;  // v_{n-1/2}
    for (const auto& b : w.bodies) halfBefore.push_back(b.mesh.velocity);
    d.longest = std::max(d.longest, w.timeStep());
    w.step();
    double kinetic = 0;
    for (std::size_t b = 0; b < w.bodies.size(); ++b)
      for (std::size_t n = 0; n < w.bodies[b].mesh.nodeCount(); ++n)
        kinetic += 0.5 * w.bodies[b].mesh.mass[n] *
                   (0.5 * (halfBefore[b][n] + w.bodies[b].mesh.velocity[n])).squaredNorm();
    // At n = 0 the start velocity is not a half-step one: the pairing starts at n = 1.
    if (i > 1) d.instantPeak = std::max(d.instantPeak, std::abs(before.total() - before.kinetic + kinetic - e0) / e0);
    d.touching += contact.statistics().lastContacts > 0;
    const double e = w.energies().total();
    d.peak = std::max(d.peak, std::abs(e - e0) / e0);
    window += e;
    if (i % kWindow == 0) {
      d.drift = std::max(d.drift, std::abs(window / kWindow - e0) / e0);
      window = 0;
    }
  }
  return d;
}

void report(const char* what, const sim::World& w, const Drift& d) {
  std::printf("%s: %d steps of %.3g s, body contact on %lld, energy drift (window mean) %.3e, peak %.3e, "
              "peak at one instant %.3e\n",
              what, kSteps, w.timeStep(), d.touching, d.drift, d.peak, d.instantPeak);
}

// Asserted: the total energy at one instant within the 0.5% of its start at
// every step (measured 0.020% and 0.25%), and the drift (window mean) within 0.5%. The
// peak of World::energies' pairing, which includes the half-step staggering at impacts,
// within 4% (measured 1.1% and 2.9%; docs/contact.md).
TEST(ContactEnergy, BouncingBlocksKeepTheirEnergy) {
  sim::World w = stackedBlocks(ContactLaw::Potential);
  const Drift d = run(w);
  report("bouncing blocks, potential law", w, d);
  EXPECT_GT(d.touching, 500);  // the blocks did meet, for many steps (879 measured)
  EXPECT_LT(d.instantPeak, 0.005);
  EXPECT_LT(d.drift, 0.005);
  EXPECT_LT(d.peak, 0.04);
}

TEST(ContactEnergy, CutBlockPressedTogetherKeepsItsEnergy) {
  sim::World w = cutBlock(ContactLaw::Potential);
  const Drift d = run(w);
  report("cut block, potential law", w, d);
  EXPECT_GT(d.touching, 1000);  // 5238 measured
  EXPECT_LT(d.instantPeak, 0.005);
  EXPECT_LT(d.drift, 0.005);
  EXPECT_LT(d.peak, 0.04);
}

// The same runs with the contact rows of the step's bound only at the nodes in reach
// (sim::ContactBound::InReach), beside the Everywhere runs above: longer steps (while the
// upper block or slab is in the air, and once they lie apart on the ground, where the
// fragment-contact rows no longer count), no runaway, and an energy error of the order
// symplectic Euler's gives the longer step (its shadow energy is within O((h omega)^2) of
// the true one). Measured, steps 1.72x as long (1.72^2 = 2.94): the window-mean drift
// 2.7x the Everywhere run's on the bouncing blocks and 2.8x on the cut block in the
// release build, 4.7x and 3.4x under the sanitizers' build (block A tumbles off B, and
// the two builds' rounding takes it along other paths); the one-instant peak 3.3x and
// 4.7x, and 7.5x and 2.5x. Allowed: 3 and 4 times the square of the step ratio (8.8x and
// 11.8x). What this guards against is far larger: the flickering step this bound first
// had took the bouncing blocks from 0.163 J to 0.54 J (over 3000x the drift).
void expectInReachEnergy(const char* what, sim::World everywhere, sim::World inReach, long long minTouching) {
  const Drift e = run(everywhere);
  const Drift d = run(inReach);
  report(what, inReach, d);
  const double ratio = d.longest / everywhere.timeStep();
  std::printf("  longest step %.4g s, %.3fx the Everywhere run's; drift %.2fx its, peak at one instant %.2fx; "
              "%.3g s simulated against %.3g s\n",
              d.longest, ratio, d.drift / e.drift, d.instantPeak / e.instantPeak, inReach.time, everywhere.time);
  EXPECT_GT(d.touching, minTouching);
  EXPECT_GT(ratio, 1.5);  // 1.716: the elements' and the ground's rows alone
  EXPECT_LT(d.drift, 3 * ratio * ratio * e.drift);
  EXPECT_LT(d.instantPeak, 4 * ratio * ratio * e.instantPeak);
}

TEST(ContactEnergy, BouncingBlocksKeepTheirEnergyUnderTheInReachStep) {
  expectInReachEnergy("bouncing blocks, potential law, in-reach step", stackedBlocks(ContactLaw::Potential),
                      stackedBlocks(ContactLaw::Potential, sim::ContactBound::InReach), 500);
}

TEST(ContactEnergy, CutBlockPressedTogetherKeepsItsEnergyUnderTheInReachStep) {
  expectInReachEnergy("cut block, potential law, in-reach step", cutBlock(ContactLaw::Potential),
                      cutBlock(ContactLaw::Potential, sim::ContactBound::InReach), 1000);
}

// The paper law on the same runs, for the record (docs/contact.md): a measurement, run
// with --gtest_also_run_disabled_tests; nothing asserted.
TEST(ContactEnergy, DISABLED_PaperLawDriftOnTheSameRuns) {
  for (int scene = 0; scene < 2; ++scene) {
    sim::World w = scene == 0 ? stackedBlocks(ContactLaw::Paper) : cutBlock(ContactLaw::Paper);
    report(scene == 0 ? "bouncing blocks, paper law" : "cut block, paper law", w, run(w));
  }
}

TEST(ContactEnergy, PairConservesMomentumAndAngularMomentum) {
  // Two blocks thrown at each other off centre, no gravity, no ground, default damping
  // (the potential law's damping also acts along dV, whose sum and moment vanish):
  // symplectic Euler changes sum m v by h sum f and sum x x m v by h sum x x f, both
  // zero up to the rounding of the pair forces (1e-16 relative per force).
  sim::Material mat = elastic();
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(blockBody("a", 2, 2, 2, Vec3(0.05, 0.05, 0.05), mat, Vec3(0, 0.015, 0.005), Vec3(2, 0.2, 0)));
  w.bodies.push_back(blockBody("b", 2, 2, 2, Vec3(0.05, 0.05, 0.05), mat, Vec3(0.052, 0, 0), Vec3(-1, 0, 0)));
  w.externalForces.push_back(std::make_unique<TetContact>());
  w.initialize();
  const Vec3 about(0.05, 0.03, 0.03);
  const Vec3 p0 = testing::linearMomentum(w), l0 = testing::angularMomentum(w, about);
  double p_scale = 0, l_scale = 0;
  for (const sim::Body& b : w.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
      p_scale += b.mesh.mass[n] * b.mesh.velocity[n].norm();
      l_scale += b.mesh.mass[n] * b.mesh.velocity[n].norm() * (b.mesh.world[n] - about).norm();
    }
  long long touching = 0;
  while (w.time < 0.02) {
    w.step();
    touching += static_cast<const TetContact&>(*w.externalForces[0]).statistics().lastContacts > 0;
  }
  ASSERT_GT(touching, 50);
  // ~10^3 steps of rounding-sized changes: 1e-12 of the scale leaves a margin of ~100.
  EXPECT_LT((testing::linearMomentum(w) - p0).norm(), 1e-12 * p_scale);
  EXPECT_LT((testing::angularMomentum(w, about) - l0).norm(), 1e-12 * l_scale);
}

}  // namespace
}  // namespace fracture::collide
