// The fracture screen's bound (sim/separation_bound.hpp) on a node's largest separation
// eigenvalue, over deformations that probe each of its parts: random strain, strains near
// rounding (E cancels there), hydrostatic tension and compression (repeated
// eigenvalues), a uniaxial stretch (where the bound is nearly tight), with and without
// viscosity. It must never fall below the exact value, since a node it clears is never
// decomposed.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "sim/internal_force.hpp"
#include "sim/separation_tensor.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

struct Case {
  const char* name;
  Mat3 F;            // applied deformation gradient (world = F material)
  double noise;      // random node displacement, fraction of the cube edge
  double speed;      // random node velocity, m/s
};

void deform(TetMesh& mesh, const Case& c, double h) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    mesh.world[n] = c.F * mesh.material[n] + c.noise * h * Vec3(u(rng), u(rng), u(rng));
    mesh.velocity[n] = c.speed * Vec3(u(rng), u(rng), u(rng));
  }
}

// Per-node bound: the screened pass's corner bounds summed as the screen sums them.
std::vector<double> nodeBounds(const TetMesh& mesh, const SeparationScratch& s) {
  std::vector<double> b(mesh.nodeCount(), 0.0);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    b[n] = nodeSeparationBound(mesh, s.cornerBound.data(), s.boundForce.data(), n);
  return b;
}

TEST(SeparationBound, NeverBelowTheExactLargestEigenvalue) {
  const Mat3 I = Mat3::Identity();
  const Mat3 Q = testing::arbitraryRotation();
  const Case cases[] = {
      {"random 1%", I, 0.01, 0.1},
      {"random 1e-9", I, 1e-9, 0.0},
      {"random 1e-12 viscous", I, 1e-12, 1e-9},
      {"hydrostatic tension", 1.01 * I, 0.0, 0.0},
      {"hydrostatic compression", 0.99 * I, 0.0, 0.0},
      {"uniaxial stretch", Vec3(1.02, 1, 1).asDiagonal(), 0.0, 0.0},
      {"rotated stretch with noise", Q * Vec3(1.03, 0.99, 1).asDiagonal(), 0.002, 0.05},
  };
  // The stable Neo-Hookean stress (block_stress.hpp) too, also crushed past its
  // Jacobian floor and inverted, where S holds terms far larger than the strain.
  const Case crushed[] = {
      {"crushed to J = 0.05", Vec3(1, 1, 0.05).asDiagonal(), 0.001, 0.0},
      {"crushed to J = 0.002", Vec3(1.01, 1, 0.002).asDiagonal(), 0.0, 0.0},
      {"inverted to J = -0.3", Q * Vec3(1, 1, -0.3).asDiagonal(), 0.001, 0.01},
  };
  for (ElasticModel model : {ElasticModel::StableNeoHookean})
    for (double damping : {0.0, 1e-3}) {
      Material m = testing::testMaterial(1e7, 0.3, 1000, 1.0, damping);
      m.model = model;
      testing::GridSpec g;
      g.nx = 3, g.ny = 3, g.nz = 2;
      g.jitter = 0.2;
      g.seed = 5;
      TetMesh mesh = testing::buildGridMesh(g, m);
      for (const Case* list : {cases, crushed})
        for (std::size_t k = 0; k < (list == cases ? std::size(cases) : std::size(crushed)); ++k) {
          const Case& c = list[k];
          deform(mesh, c, g.h);
          SeparationScratch full, screened;
          std::vector<Mat3> zeta, partial;
          std::vector<uint8_t> computed;
          separationTensors(mesh, m, full, zeta);
          screenedSeparationTensors(mesh, m, 0.0, screened, partial, computed);
          const std::vector<double> bound = nodeBounds(mesh, screened);
          for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
            EXPECT_LE(largestEigenpair(zeta[n]).value * (1 - 1e-9), bound[n])
                << "stable Neo-Hookean, " << c.name << ", damping " << damping << ", node " << n;
        }
    }
  for (double damping : {0.0, 1e-3}) {
    const Material m = testing::testMaterial(1e7, 0.3, 1000, 1.0, damping);
    testing::GridSpec g;
    g.nx = 3, g.ny = 3, g.nz = 2;
    g.jitter = 0.2;
    g.seed = 5;
    TetMesh mesh = testing::buildGridMesh(g, m);
    for (const Case& c : cases) {
      deform(mesh, c, g.h);
      SeparationScratch full, screened;
      std::vector<Mat3> zeta, partial;
      std::vector<uint8_t> computed;
      separationTensors(mesh, m, full, zeta);
      screenedSeparationTensors(mesh, m, 0.0, screened, partial, computed);
      const std::vector<double> bound = nodeBounds(mesh, screened);
      double peak = 0;
      for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
        const double exact = largestEigenpair(zeta[n]).value;
        peak = std::max(peak, exact);
        // The screen keeps a node when bound > threshold (1 - 1e-9): that margin is part
        // of the guarantee, so it is allowed here and nothing more.
        EXPECT_LE(exact * (1 - 1e-9), bound[n]) << c.name << ", damping " << damping << ", node " << n;
      }
      if (std::string(c.name) == "uniaxial stretch" && damping == 0) {
        // Tight where it matters most (a plain stretch): within 3x of the peak (measured
        // 1.8x), and tighter than the Frobenius-norm bound it replaced (measured 9.5x).
        const double top = *std::max_element(bound.begin(), bound.end());
        // The Frobenius-norm bound this one replaced: (vol/2) |F|_F |sigma|_F |beta_i|.
        std::vector<double> old(mesh.nodeCount(), 0.0);
        for (std::size_t e = 0; e < mesh.elementCount(); ++e) {
          const double b = 0.5 * mesh.volume[e] * deformationGradient(mesh, e).norm() * paperStress(mesh, m, e).norm();
          for (int c = 0; c < 4; ++c) old[mesh.elements[e][c]] += b * mesh.beta[e].row(c).norm();
        }
        const double oldTop = *std::max_element(old.begin(), old.end());
        std::printf("uniaxial stretch: largest bound / largest eigenvalue = %.3f (Frobenius bound: %.3f)\n",
                    top / peak, oldTop / peak);
        EXPECT_LT(top, 3 * peak);
        EXPECT_LT(top, oldTop);
      }
    }
  }
}

// The lemma behind the total-force bound (separation_bound.hpp): for any vectors a, b,
// lambda_max(m(a) - m(b)) <= (2/sqrt 3) |a - b|, and the constant cannot be lowered.
TEST(SeparationBound, OuterOverNormDifferenceIsAtMostTwoOverRootThreeOfTheDistance) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  std::exponential_distribution<double> len(1);
  const double k = 2 / std::sqrt(3.0);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a = len(rng) * Vec3(n(rng), n(rng), n(rng));
    Vec3 b = len(rng) * Vec3(n(rng), n(rng), n(rng));
    if (i % 2) b = (0.5 + len(rng)) * a + 1e-3 * Vec3(n(rng), n(rng), n(rng));  // nearly parallel: the hard case
    const double d = (a - b).norm();
    const Eigen::SelfAdjointEigenSolver<Mat3> es(outerOverNorm(a) - outerOverNorm(b));
    // Rounding of the 3x3 solve and of m: 1e-12 relative to the lengths, far above it.
    EXPECT_LE(es.eigenvalues()[2], k * d + 1e-12 * (a.norm() + b.norm())) << i;
    worst = std::max(worst, es.eigenvalues()[2] / d);
  }
  // The extremal pair: nearly parallel, long, with |a - b| = sqrt 3 |r - s|.
  const double r = 1e4, s = r + 1, c = 1 - 1.0 / (r * s);  // (r - s)^2 = 1, 2 r s (1 - c) = 2
  const Vec3 a(r, 0, 0), b(s * c, s * std::sqrt(1 - c * c), 0);
  const Eigen::SelfAdjointEigenSolver<Mat3> es(outerOverNorm(a) - outerOverNorm(b));
  const double extreme = std::max(std::abs(es.eigenvalues()[0]), std::abs(es.eigenvalues()[2])) / (a - b).norm();
  std::printf("largest |eig(m(a) - m(b))| / |a - b|: random %.4f, extremal pair %.6f (2/sqrt 3 = %.6f)\n", worst,
              extreme, k);
  EXPECT_GT(extreme, 1.15);  // so 1, the Lipschitz constant one might guess, would not bound it
  EXPECT_LE(extreme, k * (1 + 1e-6));
}

// The screen with the total-force bounds never clears a node whose exact largest
// eigenvalue exceeds its threshold, on random and on strongly compressed states (where
// those bounds do the clearing), and keeps zeta bit-identical where it computes it.
TEST(SeparationBound, NeverClearsANodeAboveItsThresholdUnderRandomAndCompressedStates) {
  const Mat3 I = Mat3::Identity();
  const Mat3 Q = testing::arbitraryRotation();
  const Case cases[] = {
      {"random 2%", I, 0.02, 0.2},
      {"random 0.1%", I, 0.001, 0.0},
      {"hydrostatic compression 20%", 0.8 * I, 0.0, 0.0},
      {"hydrostatic compression 20% with noise", 0.8 * I, 0.003, 0.05},
      {"rotated uniaxial compression 30% with noise", Q * Vec3(0.7, 1, 1).asDiagonal() * Q.transpose(), 0.005, 0.1},
      {"compression and shear", Q * Mat3{{0.85, 0.1, 0}, {0, 0.9, 0}, {0, 0, 0.95}}, 0.002, 0.0},
      {"hydrostatic tension 1%", 1.01 * I, 0.0, 0.0},
      {"rotated stretch with noise", Q * Vec3(1.03, 0.99, 1).asDiagonal(), 0.002, 0.05},
      {"crushed to J = 0.002 (Neo-Hookean past its floor)", Vec3(1.01, 1, 0.002).asDiagonal(), 0.0, 0.0},
  };
  int cleared = 0, kept = 0;
  for (ElasticModel model : {ElasticModel::StVenantKirchhoff, ElasticModel::StableNeoHookean})
    for (double damping : {0.0, 1e-3}) {
      Material m = testing::testMaterial(1e7, 0.3, 1000, 1.0, damping);
      m.model = model;
      testing::GridSpec g;
      g.nx = 4, g.ny = 3, g.nz = 3;
      g.jitter = 0.2;
      g.seed = 9;
      TetMesh mesh = testing::buildGridMesh(g, m);
      for (const Case& c : cases) {
        if (model == ElasticModel::StVenantKirchhoff && std::string(c.name).starts_with("crushed")) continue;
        deform(mesh, c, g.h);
        SeparationScratch full, screened;
        std::vector<Mat3> exact, partial;
        std::vector<uint8_t> computed;
        separationTensors(mesh, m, full, exact);
        std::vector<double> value(mesh.nodeCount());
        double peak = 0;
        for (std::size_t n = 0; n < mesh.nodeCount(); ++n) peak = std::max(peak, value[n] = largestEigenpair(exact[n]).value);
        // Thresholds a hair under each node's own value (the screen must keep every such
        // node), and fractions of the peak (1 mN where nothing is tensile).
        for (double fraction : {-1.0, 1e-3, 0.1, 0.5, 0.9}) {
          std::vector<double> tau(mesh.nodeCount(), fraction * std::max(peak, 1e-3));
          if (fraction < 0)
            for (std::size_t n = 0; n < mesh.nodeCount(); ++n) tau[n] = value[n] > 0 ? 0.999 * value[n] : 1e-3;
          screenedSeparationTensors(mesh, m, tau.data(), 0.0, screened, screened.blocks, partial, computed);
          // The path that also evaluates the next force pass (ForceScratch) decides alike.
          {
            SeparationScratch withPass;
            ForceScratch forces;
            std::vector<Mat3> zetaWithPass;
            std::vector<uint8_t> computedWithPass;
            screenedSeparationTensors(mesh, m, tau.data(), 0.0, withPass, forces, zetaWithPass, computedWithPass);
            EXPECT_EQ(computedWithPass, computed) << c.name;
            EXPECT_EQ(0, std::memcmp(zetaWithPass.data(), partial.data(), partial.size() * sizeof(Mat3))) << c.name;
          }
          for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
            const double threshold = tau[n];
            if (computed[n]) {
              ++kept;
              EXPECT_EQ(0, std::memcmp(partial[n].data(), exact[n].data(), sizeof(Mat3))) << c.name << ", node " << n;
            } else {
              ++cleared;
              // A cleared node is certified: no tolerance on the decision itself.
              EXPECT_LE(value[n], threshold)
                  << c.name << ", model " << int(model) << ", damping " << damping << ", node " << n;
            }
          }
        }
      }
    }
  EXPECT_GT(cleared, 0);
  EXPECT_GT(kept, 0);
}

// Under a uniform compression the interior nodes balance (F = 0) and nothing is tensile,
// so the total-force bounds clear them where the per-corner sum cannot.
TEST(SeparationBound, TotalForceBoundClearsBalancedCompressedNodes) {
  const Material m = testing::testMaterial(1e7, 0.3, 1000, 1.0, 0.0);
  testing::GridSpec g;
  g.nx = g.ny = g.nz = 4;
  g.jitter = 0.2;
  g.seed = 4;
  TetMesh mesh = testing::buildGridMesh(g, m);
  deform(mesh, {"hydrostatic compression 10%", 0.9 * Mat3::Identity(), 0.0, 0.0}, g.h);
  SeparationScratch screened;
  std::vector<Mat3> partial;
  std::vector<uint8_t> computed;
  screenedSeparationTensors(mesh, m, 0.0, screened, partial, computed);
  double worstRatio = 0;
  int interior = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    double perCorner = 0;
    for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k)
      perCorner += screened.cornerBound[mesh.incidence[k]].bound;
    if (mesh.incidenceStart[n + 1] - mesh.incidenceStart[n] != 24) continue;  // interior nodes of this grid
    ++interior;
    const double bound = nodeSeparationBound(mesh, screened.cornerBound.data(), screened.boundForce.data(), n);
    worstRatio = std::max(worstRatio, bound / perCorner);
  }
  std::printf("balanced compressed interior nodes: %d, largest bound / per-corner bound %.2e\n", interior, worstRatio);
  ASSERT_GT(interior, 0);
  // sigma+ = 0 and F = 0 to rounding: what is left is the rounding slack (kSplitError of
  // the forces, 1e-6) and |F| from rounding; 1e-4 leaves room for both.
  EXPECT_LT(worstRatio, 1e-4);
}

}  // namespace
}  // namespace fracture::sim
