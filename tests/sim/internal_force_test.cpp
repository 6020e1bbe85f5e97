// Elastic and viscous forces (docs/method.md sec. 2): gradient of the energy, rigid-motion
// invariance, zero net force and moment.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "sim/fixed_region.hpp"
#include "sim/internal_force.hpp"
#include "sim/remesh.hpp"
#include "sim/separation_tensor.hpp"
#include "sim/world.hpp"
#include "support/box_mesh.hpp"
#include "support/elastic_energy.hpp"

using namespace fracture;
using sim::Mat3;
using sim::Vec3;

namespace {

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

}  // namespace

TEST(InternalForce, IsNegativeGradientOfEnergy) {
  const sim::Material mat = test::testMaterial(1e6, 0.3);
  sim::TetMesh m = test::boxMesh(2, 2, 2, Vec3(0.1, 0.1, 0.1), mat);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.01, 0.01);  // 10% strains: far from linear
  for (auto& x : m.world) x += Vec3(u(rng), u(rng), u(rng));
  // Central differences have error O(h^2) f''' and rounding O(eps E / h): with E ~ 1 J
  // and coordinates ~0.1 m, h = 1e-6 m balances them near 1e-9 relative.
  EXPECT_LT(test::forceGradientError(m, mat, 1e-6), 1e-6);
}

TEST(InternalForce, VanishesUnderRigidMotion) {
  const sim::Material mat = test::testMaterial(1e6, 0.3);
  sim::TetMesh m = test::boxMesh(3, 2, 2, Vec3(0.3, 0.2, 0.2), mat);
  m.material[0].x() += 0;  // rest shape untouched
  // Unit-strain force scale: E * area of an element face ~ E h^2.
  const double h = 0.1, unitStrainForce = mat.youngsModulus() * h * h;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Mat3 r = randomRotation(rng);
    const Vec3 t(1.5 * trial, -2.0, 0.7);
    for (std::size_t n = 0; n < m.nodeCount(); ++n) {
      m.world[n] = r * m.material[n] + t;
      m.velocity[n] = Vec3(0.3, -1, 2) + Vec3(0.5, 1, -3).cross(m.world[n] - t);  // rigid velocity field
    }
    sim::Material damped = mat;
    damped.phi = 50;
    damped.psi = 80;
    double worst = 0;
    for (const Vec3& f : test::internalForces(m, damped)) worst = std::max(worst, f.norm());
    // Rounding of a 3x3 product on O(1) entries: F^T F - I ~ 1e-16, times E h^2.
    EXPECT_LT(worst, 1e-9 * unitStrainForce) << "trial " << trial;
  }
}

TEST(InternalForce, NetForceAndMomentOfOneElementVanish) {
  const sim::Material mat = test::testMaterial(1e6, 0.3);
  sim::TetMesh m = test::boxMesh(1, 1, 1, Vec3(0.1, 0.1, 0.1), mat);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (auto& x : m.world) x += Vec3(u(rng), u(rng), u(rng));
  for (auto& v : m.velocity) v = Vec3(u(rng), u(rng), u(rng)) * 100;
  sim::Material damped = mat;
  damped.phi = 100;
  damped.psi = 100;
  sim::ForceScratch s;
  std::vector<Vec3> f(m.nodeCount(), Vec3::Zero());
  sim::addInternalForces(m, damped, s, f);
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    Vec3 net = Vec3::Zero(), moment = Vec3::Zero();
    double scale = 0;
    for (int c = 0; c < 4; ++c) {
      const Vec3& fc = s.cornerForce[e * 4 + c];
      net += fc;
      moment += m.world[m.elements[e][c]].cross(fc);
      scale = std::max(scale, fc.norm());
    }
    // Exact in exact arithmetic (sum of beta rows is 0; F S F^T symmetric); rounding
    // of sums of four O(scale) terms is ~1e-15 relative.
    EXPECT_LT(net.norm(), 1e-12 * scale) << "element " << e;
    EXPECT_LT(moment.norm(), 1e-12 * scale * 0.2) << "element " << e;
  }
}

TEST(InternalForce, BlockedKernelMatchesReference) {
  // 2 x 3 x 2 cubes = 72 elements: 9 full blocks, so a mesh of 71 (a partial block)
  // is checked too by dropping one element.
  sim::Material mat = test::testMaterial(1e6, 0.3);
  for (int viscous = 0; viscous < 2; ++viscous) {
    mat.phi = viscous ? 30 : 0;
    mat.psi = viscous ? 50 : 0;
    sim::TetMesh m = test::boxMesh(2, 3, 2, Vec3(0.1, 0.15, 0.1), mat);
    m.elements.pop_back();
    m.initialize(mat);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-0.01, 0.01);
    for (auto& x : m.world) x += Vec3(u(rng), u(rng), u(rng));
    for (auto& v : m.velocity) v = Vec3(u(rng), u(rng), u(rng)) * 100;
    sim::ForceScratch sa, sb;
    std::vector<Vec3> fa(m.nodeCount(), Vec3::Zero()), fb(m.nodeCount(), Vec3::Zero());
    const auto pa = sim::addInternalForces(m, mat, sa, fa);
    const auto pb = sim::addInternalForcesReference(m, mat, sb, fb);
    double scale = 0, worst = 0;
    for (std::size_t n = 0; n < m.nodeCount(); ++n) {
      scale = std::max(scale, fb[n].norm());
      worst = std::max(worst, (fa[n] - fb[n]).norm());
    }
    // Same formulas in another order: agreement to a few ulps of the largest force.
    EXPECT_LT(worst, 1e-12 * scale) << "viscous " << viscous;
    EXPECT_NEAR(pa.minJacobian, pb.minJacobian, 1e-14);
    EXPECT_EQ(pa.minJacobianElement, pb.minJacobianElement);
  }
}

// The pass's summary: the smallest det F and its first element, and whether every det F
// is finite. A non-finite position in the middle of the mesh must be reported however
// many finite elements follow it (a scan that compares against a NaN minimum restarts
// after it and loses it), and the minimum is the first smallest on 1 and 2 threads.
TEST(InternalForce, SummaryFindsTheSmallestJacobianAndAnyNonFiniteOne) {
  const sim::Material mat = test::testMaterial(1e6, 0.3);
  sim::TetMesh m = test::boxMesh(12, 12, 12, Vec3(0.3, 0.3, 0.3), mat);  // 10,368 elements
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (auto& x : m.world) x += Vec3(u(rng), u(rng), u(rng));
  // Move one element's corner toward its opposite face, a third of the way into the
  // mesh: the smallest det F is among the elements around that node.
  const sim::Tet& t = m.elements[m.elementCount() / 3];
  const Vec3 face = (m.world[t[1]] + m.world[t[2]] + m.world[t[3]]) / 3;
  m.world[t[0]] = face + 0.2 * (m.world[t[0]] - face);
  // A NaN at a node of an element near the start: thousands of finite ones follow.
  sim::TetMesh bad = m;
  bad.world[bad.elements[10][0]] = Vec3(std::nan(""), 0, 0);
  const auto determinants = [](const sim::TetMesh& mesh) {
    std::vector<double> det(mesh.elementCount());
    for (std::size_t e = 0; e < mesh.elementCount(); ++e) det[e] = sim::deformationGradient(mesh, e).determinant();
    return det;
  };
  const auto pass = [&](const sim::TetMesh& mesh, int threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    sim::ForceScratch s;
    std::vector<Vec3> f(mesh.nodeCount(), Vec3::Zero());
    return sim::addInternalForces(mesh, mat, s, f);
  };
  const std::vector<double> det = determinants(m), badDet = determinants(bad);
  const std::size_t smallest = std::min_element(det.begin(), det.end()) - det.begin();
  const std::size_t firstNaN =
      std::find_if(badDet.begin(), badDet.end(), [](double d) { return !std::isfinite(d); }) - badDet.begin();
  ASSERT_GT(smallest, 0u);  // a scan that keeps its start would pass by accident
  ASSERT_LE(firstNaN, 10u);
  for (int threads : {1, 2}) {
    const sim::ForcePassSummary good = pass(m, threads), broken = pass(bad, threads);
    EXPECT_TRUE(good.finite) << threads;
    EXPECT_EQ(good.minJacobianElement, smallest) << threads;
    // The kernel's det F is the cofactor expansion of the same F (entries of order 1,
    // summed in another order): its 9 products and their sums round to at most about
    // 16 eps of |F|^3 apart (they agree to the bit on this mesh).
    EXPECT_NEAR(good.minJacobian, det[smallest], 16 * std::numeric_limits<double>::epsilon()) << threads;
    EXPECT_FALSE(broken.finite) << threads;
    EXPECT_EQ(broken.minJacobianElement, firstNaN) << threads;
  }
}

// The fracture screen evaluates the next step's force pass with its own (ForcesAhead,
// sim/internal_force.hpp): the force pass at that state must give the kernel's bits
// without running it, and run it again after anything it depends on changed.
TEST(InternalForce, PassEvaluatedAheadByTheScreenIsTheKernelsBitsAndOnlyAtItsState) {
  for (sim::ElasticModel model : {sim::ElasticModel::StVenantKirchhoff, sim::ElasticModel::StableNeoHookean})
    for (int viscous = 0; viscous < 2; ++viscous)
      for (int mixed = 0; mixed < 2; ++mixed) {
        sim::Material mat = test::testMaterial(1e6, 0.3);
        mat.model = model;
        mat.phi = viscous ? 30 : 0;
        mat.psi = viscous ? 50 : 0;
        sim::Material other = mat;  // a second material on half of the elements
        other.lambda *= 3, other.mu *= 0.5, other.model = sim::ElasticModel::StVenantKirchhoff;
        const std::vector<sim::Material> more = mixed ? std::vector<sim::Material>{other} : std::vector<sim::Material>{};
        const sim::Materials mats(mat, more);
        sim::TetMesh m = test::boxMesh(2, 3, 2, Vec3(0.1, 0.15, 0.1), mat);
        m.elements.pop_back();  // 71 elements: a partial block
        m.initialize(mat);
        if (mixed) {
          m.materialIndex.assign(m.elementCount(), 0);
          for (std::size_t e = 0; e < m.elementCount(); e += 2) m.materialIndex[e] = 1;
        }
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-0.01, 0.01);
        for (auto& x : m.world) x += Vec3(u(rng), u(rng), u(rng));
        for (auto& v : m.velocity) v = Vec3(u(rng), u(rng), u(rng)) * 100;
        const std::string label = "model " + std::to_string(int(model)) + ", viscous " + std::to_string(viscous) +
                                  ", mixed " + std::to_string(mixed);

        auto fresh = [&](std::vector<Vec3>& f, std::vector<double>& jacobian) {
          sim::ForceScratch s;
          f.assign(m.nodeCount(), Vec3::Zero());
          sim::addInternalForces(m, mats, s, f);
          jacobian = s.jacobian;
        };
        auto screen = [&](sim::ForceScratch& s) {
          sim::SeparationScratch sep;
          std::vector<Mat3> zeta;
          std::vector<uint8_t> computed;
          sim::screenedSeparationTensors(m, mats, nullptr, 1e30, sep, s, zeta, computed);
        };
        auto same = [](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
          return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
        };
        std::vector<Vec3> want, got;
        std::vector<double> wantJ;
        fresh(want, wantJ);
        sim::ForceScratch s;
        screen(s);
        got.assign(m.nodeCount(), Vec3::Zero());
        sim::addInternalForces(m, mats, s, got);
        EXPECT_EQ(s.passesReused, 1) << label;
        EXPECT_TRUE(same(got, want)) << label;
        EXPECT_EQ(0, std::memcmp(s.jacobian.data(), wantJ.data(), wantJ.size() * sizeof(double))) << label;
        // Answered once: a second pass at the same state runs the kernel (same bits).
        got.assign(m.nodeCount(), Vec3::Zero());
        sim::addInternalForces(m, mats, s, got);
        EXPECT_EQ(s.passesReused, 1) << label;
        EXPECT_TRUE(same(got, want)) << label;

        // Each change after the screen makes the pass run again, at the new state.
        enum Change { kPosition, kVelocity, kConstant, kVersion, kOtherWriter };
        for (Change change : {kPosition, kVelocity, kConstant, kVersion, kOtherWriter}) {
          const sim::TetMesh saved = m;
          const sim::Material savedMat = mat;
          screen(s);
          const long long before = s.passesReused;
          switch (change) {
            case kPosition: m.world[3].x() += 1e-9; break;
            case kVelocity: m.velocity[4].y() += 1e-6; break;
            case kConstant: mat.lambda *= 1 + 1e-12; break;
            case kVersion: ++m.version; break;
            case kOtherWriter: {
              std::vector<Vec3> df(m.nodeCount(), Vec3::Zero());
              sim::addViscousForces(m, mats, m.velocity, s, df);
              break;
            }
          }
          fresh(want, wantJ);
          got.assign(m.nodeCount(), Vec3::Zero());
          sim::addInternalForces(m, mats, s, got);
          // A velocity change reaches the forces of a viscous body only: elsewhere the
          // pass done ahead still holds, and is reused.
          const bool stale = change != kVelocity || viscous;
          EXPECT_EQ(s.passesReused, before + (stale ? 0 : 1)) << label << ", change " << change;
          EXPECT_TRUE(same(got, want)) << label << ", change " << change;
          EXPECT_EQ(0, std::memcmp(s.jacobian.data(), wantJ.data(), wantJ.size() * sizeof(double)))
              << label << ", change " << change;
          m = saved;
          mat = savedMat;
        }
      }
}

// After a split the pass done ahead is refreshed, not rerun: only the blocks of the
// elements the split rewrote or added (and of elements at a node that moved) run the
// kernel again. Every corner force and Jacobian must be the full pass's bits, since the
// kernel works lane by lane and the other elements' inputs are bitwise unchanged; and
// the rerun must be local (a split of one node of a 6x4x4 box rewrites a few dozen of
// its 576 elements: fewer than a quarter of them, block rounding included).
TEST(InternalForce, PassRefreshedAfterASplitIsTheFullPassBitForBit) {
  for (int viscous = 0; viscous < 2; ++viscous)
    for (int mixed = 0; mixed < 2; ++mixed) {
      sim::Material mat = test::testMaterial(1e6, 0.3);
      mat.phi = viscous ? 30 : 0;
      mat.psi = viscous ? 50 : 0;
      sim::Material other = mat;
      other.lambda *= 3, other.mu *= 0.5, other.model = sim::ElasticModel::StableNeoHookean;
      const std::vector<sim::Material> more = mixed ? std::vector<sim::Material>{other} : std::vector<sim::Material>{};
      const sim::Materials mats(mat, more);
      sim::TetMesh m = test::boxMesh(6, 4, 4, Vec3(0.3, 0.2, 0.2), mat);
      if (mixed) {
        m.materialIndex.assign(m.elementCount(), 0);
        for (std::size_t e = 0; e < m.elementCount(); e += 3) m.materialIndex[e] = 1;
      }
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> u(-0.002, 0.002);
      for (auto& x : m.world) x = Vec3(1.03 * x.x(), x.y(), x.z()) + Vec3(u(rng), u(rng), u(rng));
      for (auto& v : m.velocity) v = Vec3(u(rng), u(rng), u(rng)) * 100;
      const std::string label = "viscous " + std::to_string(viscous) + ", mixed " + std::to_string(mixed);
      const std::size_t before = m.elementCount();

      // kRestChange: a node's rest position moved and its elements updated, no node
      // moved or added: only the change log tells which elements differ.
      enum Case { kSplit, kSplitAndMove, kLogCleared, kRestChange };
      for (Case c : {kSplit, kSplitAndMove, kLogCleared, kRestChange}) {
        sim::TetMesh mesh = m;
        sim::ForceScratch s;
        {
          sim::SeparationScratch sep;
          std::vector<Mat3> zeta;
          std::vector<uint8_t> computed;
          sim::screenedSeparationTensors(mesh, mats, nullptr, 1e30, sep, s, zeta, computed);
        }
        int32_t node = 0;  // the node nearest the middle
        for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
          if ((mesh.material[n] - Vec3(0.15, 0.1, 0.1)).norm() < (mesh.material[node] - Vec3(0.15, 0.1, 0.1)).norm())
            node = int32_t(n);
        if (c == kRestChange) {
          mesh.material[node].x() += 1e-3;
          for (int32_t e : sim::elementsOfNode(mesh, node)) mesh.updateElement(e, mats);
        } else {
          const sim::NodeSplit split = sim::splitNode(mesh, mats, node, Vec3(1, 0.3, 0.1).normalized());
          ASSERT_TRUE(split.split) << split.reason;
          ASSERT_GT(mesh.elementCount(), before) << label;  // it appended elements and nodes
        }
        if (c == kSplitAndMove) mesh.world[0].y() += 1e-7;    // a corner node, far from the split
        if (c == kLogCleared) mesh.buildIncidence();          // the log no longer reaches back

        std::vector<Vec3> got(mesh.nodeCount(), Vec3::Zero()), want(mesh.nodeCount(), Vec3::Zero());
        sim::addInternalForces(mesh, mats, s, got);
        sim::ForceScratch full;
        sim::addInternalForces(mesh, mats, full, want);
        const std::string where = label + ", case " + std::to_string(c);
        EXPECT_EQ(s.passesReused, 0) << where;
        EXPECT_EQ(s.passesRefreshed, c == kLogCleared ? 0 : 1) << where;
        if (c != kLogCleared) {
          EXPECT_GT(s.elementsRefreshed, 0) << where;
          EXPECT_LT(s.elementsRefreshed, static_cast<long long>(mesh.elementCount() / 4)) << where;
        }
        ASSERT_EQ(s.cornerForce.size(), full.cornerForce.size()) << where;
        EXPECT_EQ(0, std::memcmp(s.cornerForce.data(), full.cornerForce.data(), full.cornerForce.size() * sizeof(Vec3)))
            << where;
        EXPECT_EQ(0, std::memcmp(s.jacobian.data(), full.jacobian.data(), full.jacobian.size() * sizeof(double)))
            << where;
        EXPECT_EQ(0, std::memcmp(got.data(), want.data(), want.size() * sizeof(Vec3))) << where;
      }
    }
}

namespace {

// A cantilever strip of the bowls' clay (Table 1: lambda 2.65e6, mu 3.97e6, rho 1013;
// undamped), thickness t = 0.015 m (the bowls' wall), length 10 t, width 2 t, clamped at
// x = 0 and set moving in its first bending mode: the time to its first return through
// the rest position is half the period of that mode. `layers` elements through t.
double cantileverHalfPeriod(int layers) {
  const double t = 0.015, length = 10 * t, width = 2 * t;
  sim::Material mat;
  mat.lambda = 2.65e6;
  mat.mu = 3.97e6;
  mat.density = 1013;
  sim::World w;
  w.gravity = Vec3::Zero();
  sim::Body b;
  b.name = "strip";
  b.material = mat;
  b.mesh = test::boxMesh(10 * layers, 2 * layers, layers, Vec3(length, width, t), mat);
  sim::FixedRegion clamp;
  clamp.kind = sim::FixedRegion::Kind::BelowPlane;
  clamp.planeNormal = Vec3::UnitX();
  clamp.planeOffset = 1e-9;
  sim::fixNodes(b.mesh, clamp);
  // The clamped-free beam's first mode, beta L = 1.8751 (Euler-Bernoulli).
  const double bl = 1.8751040687, sigma = (std::cosh(bl) + std::cos(bl)) / (std::sinh(bl) + std::sin(bl));
  const auto shape = [&](double x) {
    const double s = bl * x / length;
    return std::cosh(s) - std::cos(s) - sigma * (std::sinh(s) - std::sin(s));
  };
  int32_t tip = 0;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    if (!b.mesh.fixed[n]) b.mesh.velocity[n] = Vec3(0, 0, 0.01 * shape(b.mesh.material[n].x()) / 2);
    if (b.mesh.material[n].x() > b.mesh.material[tip].x() - 1e-12 && std::abs(b.mesh.material[n].z() - t / 2) <
        std::abs(b.mesh.material[tip].z() - t / 2) + 1e-12)
      tip = static_cast<int32_t>(n);
  }
  w.bodies.push_back(std::move(b));
  w.initialize();
  const auto lift = [&] { return w.bodies[0].mesh.world[tip].z() - w.bodies[0].mesh.material[tip].z(); };
  double before = 0, timeBefore = 0;
  bool up = false;
  while (w.time < 1.0) {
    timeBefore = w.time;
    before = lift();
    w.step();
    const double now = lift();
    up = up || now > 0;
    if (up && before > 0 && now <= 0) return timeBefore + (w.time - timeBefore) * before / (before - now);
  }
  return NAN;
}

}  // namespace

TEST(InternalForce, ACantileverStripsBendingConvergesWithTheLayersThroughItsThickness) {
  // Linear tets lock in bending: with few elements through a thickness a strip is far too
  // stiff. Against Euler-Bernoulli's first frequency (the strip's own, 10 t long, has
  // shear and a wide section's few % beside it), measured: 2.02x with one layer (the
  // bowls at mesh_size 0.015, whose wall is 0.015 thick: docs/toughness.md), 1.354x with
  // two, 1.174x with three, 1.102x with four; the excess falls 3.5x from two to four
  // layers, near second order. Bounds: over 1.8x at one layer, at least 2^1.5 from two
  // to four, under 1.15 at four.
  const double t = 0.015, length = 10 * t;
  const double youngs = 3.97e6 * (3 * 2.65e6 + 2 * 3.97e6) / (2.65e6 + 3.97e6);
  const double omega = 1.8751040687 * 1.8751040687 / (length * length) * std::sqrt(youngs * t * t / (12 * 1013));
  const double beam = M_PI / omega;  // half period, s
  double ratio[5];
  for (int layers : {1, 2, 4}) ratio[layers] = beam / cantileverHalfPeriod(layers);
  EXPECT_GT(ratio[1], 1.8);
  EXPECT_GT((ratio[2] - 1) / (ratio[4] - 1), std::pow(2.0, 1.5));
  EXPECT_LT(ratio[4], 1.15);
  EXPECT_GT(ratio[4], 1.0);
}
