// Body-body contact through the overlap-volume penalty (collide/tet_contact.hpp): momentum
// conservation, bouncing without passing through, tessellation independence, thread
// determinism, the candidate list's reuse.
#include "collide/tet_contact.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "collide/contact_scenes.hpp"
#include "collide/ground_contact.hpp"
#include "sim/state_archive.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;
using testing::blockBody;

// Two 0.1 m blocks of 3x3x3 cubes, A thrown at B off-centre (so the impact also spins
// them), no gravity, no ground.
sim::World twoBlocks(double speed, TetContactSettings settings = {}) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 2;  // a little viscosity, as the demo scenes have
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(blockBody("a", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0, 0.03, 0.01),
                               Vec3(speed, 0.1 * speed, 0)));
  w.bodies.push_back(blockBody("b", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0.105, 0, 0),
                               Vec3(-0.5 * speed, 0, 0)));
  w.externalForces.push_back(std::make_unique<TetContact>(settings));
  w.initialize();
  return w;
}

const TetContact& contactOf(const sim::World& w) { return static_cast<const TetContact&>(*w.externalForces[0]); }

TEST(TetContact, IsolatedCollisionConservesLinearAndAngularMomentum) {
  sim::World w = twoBlocks(2.0);
  const Vec3 p0 = testing::linearMomentum(w);
  const Vec3 about(0.05, 0.05, 0.05);
  const Vec3 l0 = testing::angularMomentum(w, about);
  // Scales: sum m |v| and sum m |x - o| |v| over the nodes.
  double pScale = 0, lScale = 0;
  for (const sim::Body& b : w.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
      pScale += b.mesh.mass[n] * b.mesh.velocity[n].norm();
      lScale += b.mesh.mass[n] * b.mesh.velocity[n].norm() * (b.mesh.world[n] - about).norm();
    }
  long long touching = 0;
  while (w.time < 0.03) {
    w.step();
    touching += contactOf(w).statistics().lastContacts > 0;
  }
  ASSERT_GT(touching, 50);  // the blocks did collide, for many steps (77 measured)
  // Node forces of a pair sum to zero and their moments cancel up to rounding (1e-16 of
  // each force), and symplectic Euler changes sum m x x v by h sum x x f exactly: over
  // ~10^4 steps the drift stays near 1e-12 of the scale; 1e-9 is the bound.
  EXPECT_LT((testing::linearMomentum(w) - p0).norm(), 1e-9 * pScale);
  EXPECT_LT((testing::angularMomentum(w, about) - l0).norm(), 1e-9 * lScale);
}

TEST(TetContact, ThrownBlocksBounceApartWithoutPassingThrough) {
  const double speed = 2.0;
  // The contact law alone (restitution 1: no pair damper), then with the default damper.
  TetContactSettings elastic;
  elastic.restitution = 1;
  sim::World w = twoBlocks(speed, elastic);
  const double element = 0.1 / 3;
  double deepest = 0;
  while (w.time < 0.06) {
    w.step();
    double maxA = -INFINITY, minB = INFINITY;
    for (const Vec3& x : w.bodies[0].mesh.world) maxA = std::max(maxA, x.x());
    for (const Vec3& x : w.bodies[1].mesh.world) minB = std::min(minB, x.x());
    deepest = std::max(deepest, maxA - minB);
  }
  const Vec3 va = testing::bodyVelocity(w.bodies[0]), vb = testing::bodyVelocity(w.bodies[1]);
  // Approach speed 1.5 x 2 = 3 m/s; afterwards they separate (no lock: the relative
  // normal velocity has reversed) and A stays on its side of B (no pass-through).
  EXPECT_LT(va.x() - vb.x(), -0.3) << "separation speed, m/s";
  EXPECT_LT(testing::centreOfMass(w.bodies[0]).x(), testing::centreOfMass(w.bodies[1]).x() - 0.09);
  // Penetration: the largest overlap of the x extents (measured 0.0141 m). At the
  // automatic stiffness (a strain-of-one pressure per element height) and 3 m/s against
  // a wave speed of ~37 m/s it stays a fraction of an element; the bound asked for here
  // is half an element. (With the damper the glancing blocks leave turning, and the x
  // extents of turned blocks overlap without any penetration: not a measure there.)
  EXPECT_LT(deepest, 0.5 * element);
  EXPECT_EQ(contactOf(w).statistics().meshChanges, 0);
  // The default damper (restitution 0.3) slows the parting but never locks the pair:
  // measured -0.277 m/s, centres 0.105 m apart at 0.06 s.
  sim::World damped = twoBlocks(speed);
  while (damped.time < 0.06) damped.step();
  EXPECT_LT((testing::bodyVelocity(damped.bodies[0]) - testing::bodyVelocity(damped.bodies[1])).x(), 0);
  EXPECT_LT(testing::centreOfMass(damped.bodies[0]).x(), testing::centreOfMass(damped.bodies[1]).x() - 0.09);
}

// Every node a force pushes at the current positions is one it marks in reach
// (ExternalForce::markNodesInReach), whenever it can tell: the in-reach step bound counts
// its rows there. `forces` are each asked for their forces alone.
void expectForcedNodesInReach(sim::World& w, std::size_t force, long long& told, long long& forced) {
  sim::ExternalForce& f = *w.externalForces[force];
  for (std::size_t b = 0; b < w.bodies.size(); ++b) {
    std::vector<std::uint8_t> mark(w.bodies[b].mesh.nodeCount(), 0);
    if (!f.markNodesInReach(w.bodies, b, 1e-3, mark)) continue;
    ++told;
    sim::NodeForces alone(w.bodies.size());
    for (std::size_t o = 0; o < w.bodies.size(); ++o) alone[o].assign(w.bodies[o].mesh.nodeCount(), Vec3::Zero());
    f.addForces(w.bodies, w.time, alone);
    for (std::size_t n = 0; n < mark.size(); ++n)
      if (alone[b][n].squaredNorm() > 0) {
        ++forced;
        EXPECT_TRUE(mark[n]) << f.name() << ": body " << b << " node " << n << " pushed, not in reach, t " << w.time;
      }
  }
}

TEST(TetContact, EveryNodeItPushesIsInReach) {
  // The thrown blocks' collision (both bodies; the list found again as they move) and a
  // block dropped on the ground: after every step, the nodes pushed are marked. Without
  // the restitution dampers, whose loads act on a whole fragment's rigid motion (no
  // stiffness: they are not in the bound's rows).
  TetContactSettings elastic;
  elastic.restitution = 1;
  sim::World w = twoBlocks(2.0, elastic);
  long long told = 0, forced = 0;
  while (w.time < 0.03) {
    w.step();
    expectForcedNodesInReach(w, 0, told, forced);
  }
  EXPECT_GT(forced, 1000);  // nodes pushed over the steps of contact
  EXPECT_GT(told, 0.8 * 2 * w.steps);  // it can tell at most steps (416 of 444; the rest: a list to find again)
  // And it is local: before they meet (5 mm apart, within the list's margin), only
  // block A's elements facing B are in reach, none on its far side (x < 0.03 m; its
  // elements are 0.033 m).
  sim::World apart = twoBlocks(2.0, elastic);
  apart.step();
  std::vector<std::uint8_t> mark(apart.bodies[0].mesh.nodeCount(), 0);
  ASSERT_TRUE(apart.externalForces[0]->markNodesInReach(apart.bodies, 0, 1e-3, mark));
  int near = 0, far = 0;
  for (std::size_t n = 0; n < mark.size(); ++n)
    if (mark[n]) (apart.bodies[0].mesh.world[n].x() < 0.03 ? far : near)++;
  EXPECT_GT(near, 0);
  EXPECT_EQ(far, 0);

  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  sim::World g;
  g.bodies.push_back(blockBody("dropped", 2, 2, 2, Vec3(0.05, 0.05, 0.05), mat, Vec3(0, 0, 0.002), Vec3(0.2, 0, -0.5),
                               Eigen::AngleAxisd(0.3, Vec3(1, 1, 0).normalized()).toRotationMatrix()));
  GroundSettings ground;
  ground.restitution = 1;
  g.externalForces.push_back(std::make_unique<GroundContact>(ground));
  g.initialize();
  long long gTold = 0, gForced = 0;
  while (g.time < 0.03) {
    g.step();
    expectForcedNodesInReach(g, 0, gTold, gForced);
  }
  EXPECT_EQ(gTold, g.steps);  // the ground always can
  EXPECT_GT(gForced, 100);
  std::printf("fragment contact: told %lld of %lld, %lld pushed nodes; ground: %lld pushed nodes\n", told,
              2 * w.steps, forced, gForced);
}

TEST(TetContact, CandidateListIsReusedAcrossSteps) {
  sim::World w = twoBlocks(2.0);
  for (int i = 0; i < 2000; ++i) w.step();
  const auto& s = contactOf(w).statistics();
  // Nodes move at most ~3 m/s x 1e-5 s per step against a margin of 0.2 x 5 mm: dozens of
  // steps per rebuild at least; 10x fewer rebuilds than steps is a loose bound.
  EXPECT_LT(s.rebuilds * 10, s.steps);
  EXPECT_GT(s.rebuilds, 0);
}

// The pressed-together force of two blocks overlapping by d over their whole face is
// k A d for any tessellation (the overlap volume of the union of tets is exact).
TEST(TetContact, StaticPressForceIsTessellationIndependent) {
  const double k = 1e8, d = 0.002, side = 0.1;
  const sim::Material mat = test::testMaterial();
  TetContactSettings settings;
  settings.stiffness = k;
  settings.law = ContactLaw::Paper;  // k V is tessellation independent; k V^2 / 2 is not (docs/contact.md)
  double forces[2];
  const int meshes[2][3] = {{2, 2, 2}, {4, 3, 3}};
  for (int i = 0; i < 2; ++i) {
    std::vector<sim::Body> bodies;
    bodies.push_back(blockBody("low", meshes[i][0], meshes[i][1], meshes[i][2], Vec3(side, side, side), mat,
                               Vec3::Zero()));
    // The upper block is meshed differently from the lower one and from the other trial.
    bodies.push_back(blockBody("high", meshes[1 - i][1], meshes[1 - i][0], 3, Vec3(side, side, side), mat,
                               Vec3(0, 0, side - d)));
    TetContact contact(settings);
    sim::NodeForces f(2);
    for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
    contact.addForces(bodies, 0, f);
    forces[i] = contact.bodyForces()[1].z();
    // Net force on the pair is zero (up to the rounding of ~100 contact terms).
    EXPECT_NEAR((contact.bodyForces()[0] + contact.bodyForces()[1]).norm(), 0.0, 1e-9 * std::abs(forces[i]));
  }
  const double expected = k * side * side * d;  // 2000 N
  // The volumes are exact; the direction is the surfaces' normal except for the few
  // pairs whose overlap touches neither surface (an element reaching the surface only at
  // a vertex), which take the tilted all-face normal: measured 1.5e-4 short. 1e-3 bounds
  // that; 5% is the bound between meshings.
  EXPECT_NEAR(forces[0], expected, 1e-3 * expected);
  EXPECT_NEAR(forces[1], expected, 1e-3 * expected);
  EXPECT_NEAR(forces[0], forces[1], 0.05 * expected);
}

TEST(GroundContact, StaticPressForceIsTessellationIndependent) {
  const double k = 1e8, d = 0.003, side = 0.1;
  const sim::Material mat = test::testMaterial();
  GroundSettings g;
  g.stiffness = k;
  double forces[2];
  const int meshes[2][3] = {{2, 2, 2}, {5, 3, 4}};
  for (int i = 0; i < 2; ++i) {
    std::vector<sim::Body> bodies;
    bodies.push_back(blockBody("block", meshes[i][0], meshes[i][1], meshes[i][2], Vec3(side, side, side), mat,
                               Vec3(0, 0, -d)));
    GroundContact ground(g);
    sim::NodeForces f(1, std::vector<Vec3>(bodies[0].mesh.nodeCount(), Vec3::Zero()));
    ground.addForces(bodies, 0, f);
    Vec3 total = Vec3::Zero();
    for (const Vec3& x : f[0]) total += x;
    forces[i] = total.z();
  }
  const double expected = k * side * side * d;
  EXPECT_NEAR(forces[0], expected, 1e-9 * expected);  // a sum of exact clipped volumes
  EXPECT_NEAR(forces[1], expected, 1e-9 * expected);
  EXPECT_NEAR(forces[0], forces[1], 0.05 * expected);
}

// A block dropped on the ground and left to settle: the resting contact force equals
// the weight, and the sink depth m g / (k A) (the tessellation-dependent quantity at a
// given stiffness) agrees between meshings.
TEST(GroundContact, RestingBlockSinksTheSameForTwoMeshings) {
  const double k = 2e7, side = 0.1;
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 20;  // settle quickly
  double sink[2];
  const int meshes[2][3] = {{2, 2, 2}, {3, 4, 3}};
  for (int i = 0; i < 2; ++i) {
    sim::World w;
    w.bodies.push_back(blockBody("block", meshes[i][0], meshes[i][1], meshes[i][2], Vec3(side, side, side), mat,
                                 Vec3(0, 0, 0.001)));
    GroundSettings g;
    g.stiffness = k;
      g.damping = 1.0;
    w.externalForces.push_back(std::make_unique<GroundContact>(g));
    w.initialize();
    w.advanceTo(0.25);
    double lowest = INFINITY;
    for (const Vec3& x : w.bodies[0].mesh.world) lowest = std::min(lowest, x.z());
    sink[i] = -lowest;
  }
  // m g / (k A) = 1 kg x 9.81 / (2e7 x 0.01) = 4.9e-5 m, plus the block's own elastic
  // sag at the bottom face (zero: it is uniform there). 5% is the bound.
  const double expected = 1.0 * 9.81 / (k * side * side);
  EXPECT_NEAR(sink[0], expected, 0.05 * expected);
  EXPECT_NEAR(sink[1], expected, 0.05 * expected);
}

TEST(TetContact, BitIdenticalForOneAndTwoThreads) {
  std::vector<Vec3> x[2];
  for (int threads = 1; threads <= 2; ++threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    sim::World w = twoBlocks(2.0);
    for (int i = 0; i < 1500; ++i) w.step();
    x[threads - 1] = w.bodies[0].mesh.world;
    x[threads - 1].insert(x[threads - 1].end(), w.bodies[1].mesh.world.begin(), w.bodies[1].mesh.world.end());
  }
  ASSERT_EQ(x[0].size(), x[1].size());
  EXPECT_EQ(std::memcmp(x[0].data(), x[1].data(), x[0].size() * sizeof(Vec3)), 0);
}

}  // namespace
}  // namespace fracture::collide

namespace fracture::collide {
namespace {

using testing::appendMesh;

// Two blocks in one mesh (as fragments of one body are after fracture), thrown at each
// other: with self contact (the body can break) they bounce; with it off they pass.
sim::World fragmentsWorld(TetContactSettings::Self self, TetContactSettings s = {}) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 2;
  mat.toughness = 1e12;  // breakable in principle: self contact on by default
  sim::Body a = blockBody("a", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0, 0, 0), Vec3(1.5, 0, 0));
  const sim::Body b = blockBody("b", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0.105, 0.02, 0), Vec3(-1.5, 0, 0));
  sim::TetMesh& m = a.mesh;
  appendMesh(m, b.mesh);
  m.initialize(mat);
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(std::move(a));
  s.self = self;
  w.externalForces.push_back(std::make_unique<TetContact>(s));
  w.initialize();
  return w;
}

double meanVelocityX(const sim::TetMesh& m, std::size_t from, std::size_t to) {
  double v = 0;
  for (std::size_t n = from; n < to; ++n) v += m.velocity[n].x();
  return v / static_cast<double>(to - from);
}

TEST(TetContact, FragmentsOfOneBodyCollideWithEachOther) {
  for (const auto self : {TetContactSettings::Self::Breakable, TetContactSettings::Self::None}) {
    sim::World w = fragmentsWorld(self);
    const std::size_t half = w.bodies[0].mesh.nodeCount() / 2;
    while (w.time < 0.06) w.step();
    const sim::TetMesh& m = w.bodies[0].mesh;
    const double va = meanVelocityX(m, 0, half), vb = meanVelocityX(m, half, m.nodeCount());
    if (self == TetContactSettings::Self::Breakable) {
      // They met (3 m/s closing) and separate again: the first fragment now moves back.
      EXPECT_LT(va - vb, -0.3) << "separation speed, m/s";
      EXPECT_GT(contactOf(w).statistics().contacts, 0);
    } else {
      // No self contact: they pass through each other untouched (speeds unchanged up to
      // the viscous wobble, 1e-9 of 1.5 m/s: no force acted at all).
      EXPECT_NEAR(va, 1.5, 1e-9);
      EXPECT_NEAR(vb, -1.5, 1e-9);
    }
  }
}

// Gap certificates (collide/gap_certificate.hpp) only skip tests whose answer they
// know: two blocks thrown at each other, and two fragments of one body, run with and
// without them through approach, impact and rebound give the same bits every step, while
// most candidate tests are skipped.
TEST(TetContact, GapCertificatesKeepTheBitsAndSkipMostTests) {
  for (int world = 0; world < 2; ++world) {
    std::vector<std::vector<Vec3>> x[2];
    long long skipped = 0, tests = 0, contacts = 0;
    for (int on = 0; on < 2; ++on) {
      TetContactSettings settings;
      settings.gapCertificates = on != 0;
      sim::World w =
          world == 0 ? twoBlocks(2.0, settings) : fragmentsWorld(TetContactSettings::Self::Breakable, settings);
      for (int i = 0; i < 1500; ++i) {
        w.step();
        for (const sim::Body& b : w.bodies) x[on].push_back(b.mesh.world);
      }
      if (on) {
        skipped = contactOf(w).statistics().certifiedApart;
        tests = contactOf(w).statistics().pairTests;
        contacts = contactOf(w).statistics().contacts;
      }
    }
    ASSERT_EQ(x[0].size(), x[1].size());
    for (std::size_t k = 0; k < x[0].size(); ++k) {
      ASSERT_EQ(x[0][k].size(), x[1][k].size());
      ASSERT_EQ(std::memcmp(x[0][k].data(), x[1][k].data(), x[0][k].size() * sizeof(Vec3)), 0) << "world " << world << " at " << k;
    }
    EXPECT_GT(contacts, 0) << world;       // they did touch
    EXPECT_GT(skipped, tests / 4) << world;  // and the certificates did skip tests
  }
}

// fragmentsWorld's two blocks, 3 cm apart, joined by one bridging element into one
// fragment, and all of it falling at 20 m/s (no ground): one breakable body alone.
sim::World bridgedFragmentsWorld(TetContactSettings s) {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 2;
  mat.toughness = 1e12;  // breakable in principle (self contact between fragments), never breaks
  const Vec3 fall(0, 0, -20);
  sim::Body a = blockBody("a", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0, 0, 0), Vec3(1.5, 0, 0) + fall);
  const sim::Body b =
      blockBody("b", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0.13, 0.02, 0), Vec3(-1.5, 0, 0) + fall);
  sim::TetMesh& m = a.mesh;
  const auto nearest = [&](const std::vector<Vec3>& x, const Vec3& p, std::size_t from) {
    std::size_t best = from;
    for (std::size_t n = from; n < x.size(); ++n)
      if ((x[n] - p).squaredNorm() < (x[best] - p).squaredNorm()) best = n;
    return static_cast<int32_t>(best);
  };
  const int32_t offset = appendMesh(m, b.mesh);
  // The bridge: three corners of A's +x face and one of B's -x face.
  const double c = 0.1 / 3;  // the grid spacing
  sim::Tet bridge{nearest(m.material, Vec3(0.1, c, c), 0), nearest(m.material, Vec3(0.1, 2 * c, c), 0),
                  nearest(m.material, Vec3(0.1, c, 2 * c), 0),
                  nearest(m.material, Vec3(0.13, 0.02 + c, c), std::size_t(offset))};
  if (sim::signedVolume(m.material[bridge[0]], m.material[bridge[1]], m.material[bridge[2]], m.material[bridge[3]]) < 0)
    std::swap(bridge[1], bridge[2]);
  m.elements.push_back(bridge);
  m.initialize(mat);
  sim::World w;
  w.gravity = Vec3::Zero();
  w.bodies.push_back(std::move(a));
  s.self = TetContactSettings::Self::Breakable;
  w.externalForces.push_back(std::make_unique<TetContact>(s));
  w.initialize();
  return w;
}

// Gives corner c of element e a node of its own (a copy of the one it had), as a node
// split does: the element stays joined to the rest by its three other nodes.
void splitCorner(sim::World& w, std::size_t e, int c) {
  sim::TetMesh& m = w.bodies[0].mesh;
  const int32_t old = m.elements[e][c];
  const int32_t copy = m.addNode(m.material[old]);
  m.world[copy] = m.world[old];
  m.velocity[copy] = m.velocity[old];
  m.elements[e][c] = copy;
  m.initialize(w.bodies[0].materials());
  w.initialize();  // the world's node arrays and step, as after a remesh
}

std::string contactState(const sim::World& w) {
  sim::StateWriter out;
  contactOf(w).saveState(out, w.bodies);
  return std::string(out.bytes());
}

// A breakable body still one fragment, with no other body, has no possible candidate
// pair: the contact sets its list empty without searching the trees, and searches once
// the body is two fragments. Against a run that searches every time the positions and the
// contact's checkpointed state (what the run log's state hash covers: list, reference
// positions, counts) are the same bits at every step, through the cut and the fragments'
// impact.
TEST(TetContact, ALoneOneFragmentBodyIsNotSearchedAndKeepsTheBits) {
  // Steps of 1.35e-4 s: the body falls 2.7 mm a step, about the margin, and the blocks
  // close 0.4 mm; cut at 5.4 ms they meet 4.7 ms later.
  constexpr int kSplit = 20, kLone = 40, kSplitAgain = 60, kSteps = 400;
  std::vector<std::vector<Vec3>> x[2];
  std::vector<std::string> state[2];
  TetContactStatistics lone[2], end[2];
  for (int skip = 0; skip < 2; ++skip) {
    TetContactSettings settings;
    settings.skipKnownEmpty = skip != 0;
    sim::World w = bridgedFragmentsWorld(settings);
    for (int i = 0; i < kSteps; ++i) {
      if (i == kSplit) splitCorner(w, 0, 0);  // a local change, still one fragment
      if (i == kLone) {
        lone[skip] = contactOf(w).statistics();
        splitCorner(w, w.bodies[0].mesh.elementCount() - 1, 3);  // the bridge cut: two fragments
      }
      if (i == kSplitAgain) splitCorner(w, 1, 0);  // a local change with pairs to find
      w.step();
      x[skip].push_back(w.bodies[0].mesh.world);
      state[skip].push_back(contactState(w));
    }
    end[skip] = contactOf(w).statistics();
  }
  for (std::size_t k = 0; k < x[0].size(); ++k) {
    ASSERT_EQ(x[0][k].size(), x[1][k].size());
    ASSERT_EQ(std::memcmp(x[0][k].data(), x[1][k].data(), x[0][k].size() * sizeof(Vec3)), 0) << "step " << k;
    ASSERT_EQ(state[0][k], state[1][k]) << "step " << k;
  }
  // While alone and whole: the list was renewed as the body fell past the margin (20
  // rebuilds in 40 steps measured) and patched after the split, never by a search.
  EXPECT_GE(lone[1].rebuilds, 10);
  EXPECT_EQ(lone[1].patches, 1);
  EXPECT_EQ(lone[1].searches, 0);
  EXPECT_EQ(lone[1].knownEmpty, lone[1].rebuilds + lone[1].patches);
  EXPECT_EQ(lone[0].rebuilds, lone[1].rebuilds);
  EXPECT_EQ(lone[0].searches, lone[0].rebuilds + lone[0].patches);  // the searching run
  EXPECT_EQ(lone[0].knownEmpty, 0);
  // Two fragments: every rebuild and patch searched, and the fragments met.
  EXPECT_EQ(end[1].searches - lone[1].searches, (end[1].rebuilds + end[1].patches) - (lone[1].rebuilds + lone[1].patches));
  EXPECT_GT(end[1].patches, lone[1].patches);
  EXPECT_EQ(end[1].rebuilds, end[0].rebuilds);
  EXPECT_GT(end[1].contacts, 0);
  EXPECT_EQ(end[1].contacts, end[0].contacts);
}

TEST(TetContact, MeshChangeRefreshesTheSurfaceAndThePairs) {
  // Start with one mesh, then swap in a finer one (as a remesh changes the counts): the
  // contact notices, recomputes the boundary, and its pairs equal the brute-force set.
  const sim::Material mat = test::testMaterial();
  std::vector<sim::Body> bodies;
  bodies.push_back(blockBody("low", 2, 2, 2, Vec3(0.1, 0.1, 0.1), mat, Vec3::Zero()));
  bodies.push_back(blockBody("high", 2, 2, 2, Vec3(0.1, 0.1, 0.1), mat, Vec3(0.01, 0, 0.098)));
  TetContact contact;
  sim::NodeForces f(2);
  const auto run = [&] {
    for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
    contact.addForces(bodies, 0, f);
  };
  run();
  EXPECT_EQ(contact.statistics().meshChanges, 0);
  bodies[1] = blockBody("high", 3, 2, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0.01, 0, 0.098));
  run();
  EXPECT_EQ(contact.statistics().meshChanges, 1);
  BroadPhaseInput input;
  for (const sim::Body& b : bodies) {
    input.elements.push_back(meshBoundary(b.mesh).elements);
    input.selfContact.push_back(0);
  }
  EXPECT_EQ(contact.candidates(), bruteForcePairs(bodies, input, contact.margin()));
}

}  // namespace
}  // namespace fracture::collide

namespace fracture::collide {
namespace {

// A block sliding on the ground at v0 stops after v0^2 / (2 mu g) under Coulomb friction,
// and slides on unchanged without it. The restitution damper (restitution.hpp) acts on the
// upward half of the block's rocking, a mean push into the ground: it stops sooner.
TEST(GroundContact, FrictionStopsASlidingBlockAtTheCoulombDistance) {
  const double v0 = 1.0, mu = 0.5, g = 9.81;
  const double coulomb = v0 * v0 / (2 * mu * g);  // 0.1019 m
  for (const double restitution : {1.0, 0.3})
    for (const double friction : {mu, 0.0}) {
      sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
      mat.psi = 5;
      sim::World w;
      // Resting at its sink depth m g / (k A) already, so it starts sliding, not bouncing.
      GroundSettings s;
      s.stiffness = 1e8;
      s.damping = 1.0;
      s.friction = friction;
      s.restitution = restitution;
      const double sink = 1.0 * g / (s.stiffness * 0.01);
      w.bodies.push_back(blockBody("block", 3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0, 0, -sink), Vec3(v0, 0, 0)));
      w.externalForces.push_back(std::make_unique<GroundContact>(s));
      w.initialize();
      const double x0 = testing::centreOfMass(w.bodies[0]).x();
      const double stopTime = v0 / (mu * g);  // 0.2 s
      w.advanceTo(1.5 * stopTime);
      const double travelled = testing::centreOfMass(w.bodies[0]).x() - x0;
      const double speed = testing::bodyVelocity(w.bodies[0]).x();
      if (friction > 0 && restitution == 1) {
        // Measured 0.1018. 1%: the regularization below 1 mm/s and the normal force's
        // ripple while the block rocks on its leading edge.
        EXPECT_NEAR(travelled, coulomb, 0.01 * coulomb);
      } else if (friction > 0) {
        // Measured 0.0922 (0.90 of Coulomb's): never farther, and within 15%.
        EXPECT_LT(travelled, coulomb);
        EXPECT_GT(travelled, 0.85 * coulomb);
      }
      if (friction > 0) {
        // Stopped: what is left is the elastic sway of the stuck block (measured 0.007 m/s).
        EXPECT_NEAR(speed, 0.0, 0.02);
      } else {
        // Frictionless: every ground force is normal (the damper's too), so the mean
        // horizontal velocity stays v0 up to the rounding of the mass-weighted sum (1e-12).
        EXPECT_NEAR(speed, v0, 1e-12) << "restitution " << restitution;
      }
    }
}

}  // namespace
}  // namespace fracture::collide

namespace fracture::collide {
namespace {

TEST(GroundContact, BitIdenticalForOneAndTwoThreads) {
  // 1200 elements: more than one parallel chunk of the ground pass; sliding with friction.
  std::vector<Vec3> x[2];
  for (int threads = 1; threads <= 2; ++threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
    mat.psi = 2;
    sim::World w;
    w.bodies.push_back(blockBody("slab", 10, 10, 2, Vec3(0.3, 0.3, 0.06), mat, Vec3(0, 0, -0.001), Vec3(0.5, 0, 0)));
    GroundSettings g;
    g.friction = 0.4;
    w.externalForces.push_back(std::make_unique<GroundContact>(g));
    w.initialize();
    for (int i = 0; i < 300; ++i) w.step();
    x[threads - 1] = w.bodies[0].mesh.world;
  }
  EXPECT_EQ(std::memcmp(x[0].data(), x[1].data(), x[0].size() * sizeof(Vec3)), 0);
}

}  // namespace
}  // namespace fracture::collide

namespace fracture::collide {
namespace {

TEST(TetContact, NodePenetrationConservesMomentumAndBounces) {
  TetContactSettings s;
  s.method = TetContactSettings::Method::NodePenetration;
  sim::World w = twoBlocks(2.0, s);
  const Vec3 p0 = testing::linearMomentum(w);
  const Vec3 about(0.05, 0.05, 0.05);
  const Vec3 l0 = testing::angularMomentum(w, about);
  double pScale = 0, lScale = 0;
  for (const sim::Body& b : w.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
      pScale += b.mesh.mass[n] * b.mesh.velocity[n].norm();
      lScale += b.mesh.mass[n] * b.mesh.velocity[n].norm() * (b.mesh.world[n] - about).norm();
    }
  while (w.time < 0.06) w.step();
  ASSERT_GT(contactOf(w).statistics().contacts, 100);
  // The reaction -w_i f on the element has the node force's net force and moment
  // (sum w = 1, sum w p = x): exact up to rounding, as for overlap volumes.
  EXPECT_LT((testing::linearMomentum(w) - p0).norm(), 1e-9 * pScale);
  EXPECT_LT((testing::angularMomentum(w, about) - l0).norm(), 1e-9 * lScale);
  const Vec3 va = testing::bodyVelocity(w.bodies[0]), vb = testing::bodyVelocity(w.bodies[1]);
  EXPECT_LT(va.x() - vb.x(), -0.3) << "separation speed, m/s";
  EXPECT_LT(testing::centreOfMass(w.bodies[0]).x(), testing::centreOfMass(w.bodies[1]).x() - 0.09);
}

TEST(TetContact, NodePenetrationPressForceIsNearOverlapVolumes) {
  // A 6 cm block pressed d into a 10 cm one. With overlap volumes this is k A d exactly;
  // with node penetration each surface node d deep carries (k/2) d over its facing area
  // only if the element it is in has a surface face it can leave through, and only the
  // nodes that happen to lie in the footprint count: measured 0.35 k A d on these meshes
  // (the method's tessellation dependence, README). The test pins that it pushes, in the
  // right direction, balanced, and not more than k A d.
  const double k = 1e8, d = 0.002, side = 0.1, small = 0.06;
  const sim::Material mat = test::testMaterial();
  TetContactSettings s;
  s.stiffness = k;
  s.method = TetContactSettings::Method::NodePenetration;
  std::vector<sim::Body> bodies;
  bodies.push_back(blockBody("low", 2, 2, 2, Vec3(side, side, side), mat, Vec3::Zero()));
  bodies.push_back(blockBody("high", 3, 3, 3, Vec3(small, small, small), mat, Vec3(0.02, 0.02, side - d)));
  TetContact contact(s);
  sim::NodeForces f(2);
  for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
  contact.addForces(bodies, 0, f);
  const double expected = k * small * small * d;
  EXPECT_GT(contact.bodyForces()[1].z(), 0.2 * expected);
  EXPECT_LT(contact.bodyForces()[1].z(), 1.0 * expected);
  EXPECT_LT(std::hypot(contact.bodyForces()[1].x(), contact.bodyForces()[1].y()), 0.05 * expected);
  EXPECT_NEAR((contact.bodyForces()[0] + contact.bodyForces()[1]).norm(), 0.0, 1e-9 * expected);
}

}  // namespace
}  // namespace fracture::collide

