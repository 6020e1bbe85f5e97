// The fracture screen's bound (sim/separation_bound.hpp) on a node's largest separation
// eigenvalue, over deformations that probe each of its parts: random strain, strains near
// rounding (E cancels there), hydrostatic tension and compression (repeated
// eigenvalues), a uniaxial stretch (where the bound is nearly tight), with and without
// viscosity. It must never fall below the exact value, since a node it clears is never
// decomposed.
#include <gtest/gtest.h>

#include <cstdio>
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
    for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) b[n] += s.cornerBound[mesh.incidence[k]];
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

}  // namespace
}  // namespace fracture::sim
