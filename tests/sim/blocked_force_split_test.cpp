// The blocked tensile/compressive force split (sim/blocked_force_split.hpp): its Jacobi
// eigen-decomposition against Eigen's iterative solver, the split forces against a
// reference built on that solver, and each element's bits independent of its lane.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>

#include "sim/blocked_force_split.hpp"
#include "sim/internal_force.hpp"
#include "sim/separation_tensor.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// Symmetric test matrices: random, and the hard cases for eigenvectors (repeated and
// nearly repeated eigenvalues, rank one, zero, hydrostatic, diagonal).
std::vector<Mat3> testMatrices() {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Mat3> out;
  for (int i = 0; i < 200; ++i) {
    Mat3 a;
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) a(r, c) = a(c, r) = u(rng);
    out.push_back(a);
  }
  const Vec3 spectra[] = {{1, 1, 2}, {1, 1, 1}, {-2, 1, 1}, {1, 1 + 1e-9, 3}, {0, 0, 1}, {0, 0, 0},
                          {1e6, -1, 1e-6}, {-3, -3, -3 + 1e-12}, {5, -5, 0}};
  for (const Vec3& s : spectra)
    for (int i = 0; i < 10; ++i) {
      const Mat3 q = i == 0 ? Mat3::Identity() : randomRotation(rng);
      out.push_back(q * s.asDiagonal() * q.transpose());
    }
  return out;
}

TEST(BlockedForceSplit, JacobiMatchesEigensIterativeSolverAndIsOrthonormal) {
  double worstValue = 0, worstResidual = 0, worstOrtho = 0;
  int mostSweeps = 0;
  for (const Mat3& a : testMatrices()) {
    Vec3 values;
    Mat3 vectors;
    int sweeps = 0;
    jacobiEigen(a, values, vectors, sweeps);
    mostSweeps = std::max(mostSweeps, sweeps);
    const double scale = std::max(a.norm(), 1e-300);
    Eigen::SelfAdjointEigenSolver<Mat3> ref(a);  // the iterative (QL) solver: backward stable
    Vec3 sorted = values;
    std::sort(sorted.data(), sorted.data() + 3);
    worstValue = std::max(worstValue, (sorted - ref.eigenvalues()).norm() / scale);
    worstResidual = std::max(worstResidual, (a * vectors - vectors * values.asDiagonal()).norm() / scale);
    worstOrtho = std::max(worstOrtho, (vectors.transpose() * vectors - Mat3::Identity()).norm());
  }
  std::printf("Jacobi: eigenvalues %.2e, residual %.2e, orthogonality %.2e (relative); at most %d sweeps\n",
              worstValue, worstResidual, worstOrtho, mostSweeps);
  // Both solvers are backward stable: their eigenvalues agree to a small multiple of the
  // unit roundoff (1.1e-16) times |A|, and Jacobi's V is orthonormal as accurately.
  EXPECT_LT(worstValue, 1e-14);
  EXPECT_LT(worstResidual, 1e-14);
  EXPECT_LT(worstOrtho, 1e-14);
  EXPECT_LT(mostSweeps, kJacobiMaxSweeps);  // converged, not cut off
}

// The reference split: sigma+ from Eigen's iterative solver, forces by eq. 27 in Eigen.
ElementForceSplit referenceSplit(const TetMesh& mesh, const Materials& m, std::size_t e) {
  const Mat3 F = deformationGradient(mesh, e);
  const Mat3 sigma = 2.0 * secondPiolaStress(F, deformationRate(mesh, e), m[mesh.elementMaterial(e)]);
  Eigen::SelfAdjointEigenSolver<Mat3> es(sigma);
  Mat3 plus = Mat3::Zero();
  for (int i = 0; i < 3; ++i)
    if (es.eigenvalues()[i] > 0) plus += es.eigenvalues()[i] * es.eigenvectors().col(i) * es.eigenvectors().col(i).transpose();
  const double halfVol = 0.5 * mesh.volume[e];
  ElementForceSplit out;
  const Eigen::Matrix<double, 3, 4> total = -halfVol * (F * sigma) * mesh.beta[e].transpose();
  out.tensile = -halfVol * (F * plus) * mesh.beta[e].transpose();
  out.compressive = total - out.tensile;
  return out;
}

TEST(BlockedForceSplit, ForcesMatchTheIterativeSolversSplitAndDoNotDependOnTheLane) {
  for (ElasticModel model : {ElasticModel::StVenantKirchhoff, ElasticModel::StableNeoHookean})
    for (double damping : {0.0, 1e-3}) {
      Material mat = testing::testMaterial(1e7, 0.3, 1000, 1.0, damping);
      mat.model = model;
      testing::GridSpec g;
      g.nx = 3, g.ny = 3, g.nz = 2;
      g.jitter = 0.2;
      TetMesh mesh = testing::buildGridMesh(g, mat);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> u(-1, 1);
      const Mat3 q = randomRotation(rng);
      // A uniaxial stretch (two zero principal stresses: the repeated case) plus noise.
      for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
        mesh.world[n] = q * Vec3(1.02, 1, 1).asDiagonal() * q.transpose() * mesh.material[n] +
                        (n % 3 == 0 ? 0.0 : 1e-3) * g.h * Vec3(u(rng), u(rng), u(rng));
        mesh.velocity[n] = 0.05 * Vec3(u(rng), u(rng), u(rng));
      }
      const std::size_t ne = mesh.elementCount();
      double worst = 0;
      for (std::size_t e = 0; e < ne; ++e) {
        const ElementForceSplit a = elementForceSplit(mesh, mat, e), b = referenceSplit(mesh, mat, e);
        const double scale = 0.5 * mesh.volume[e] * deformationGradient(mesh, e).norm() * paperStress(mesh, mat, e).norm() *
                             mesh.beta[e].norm();
        worst = std::max(worst, std::max((a.tensile - b.tensile).norm(), (a.compressive - b.compressive).norm()) / scale);
      }
      // sigma+ is a Lipschitz function of sigma (|A+ - B+|_F <= sqrt 2 |A - B|_F), so
      // two backward-stable splits agree to a few ulp of |sigma| and the forces to that
      // of (vol/2) |F| |sigma| |beta|, whatever the eigenvalue gaps.
      EXPECT_LT(worst, 1e-13) << "model " << int(model) << ", damping " << damping;

      // The same elements split in reverse order, in one call and one at a time: same bits.
      std::vector<int32_t> all(ne), reversed(ne);
      for (std::size_t e = 0; e < ne; ++e) all[e] = int32_t(e), reversed[e] = int32_t(ne - 1 - e);
      std::vector<Vec3> t0(ne * 4), c0(ne * 4), t1(ne * 4), c1(ne * 4);
      blockedForceSplit(mesh, mat, damping > 0, all.data(), ne, true, t0.data(), c0.data());
      blockedForceSplit(mesh, mat, damping > 0, reversed.data(), ne, true, t1.data(), c1.data());
      EXPECT_EQ(0, std::memcmp(t0.data(), t1.data(), t0.size() * sizeof(Vec3)));
      EXPECT_EQ(0, std::memcmp(c0.data(), c1.data(), c0.size() * sizeof(Vec3)));
      for (std::size_t e = 0; e < ne; e += 5) {
        const ElementForceSplit one = elementForceSplit(mesh, mat, e);
        for (int c = 0; c < 4; ++c) {
          EXPECT_EQ(0, std::memcmp(one.tensile.col(c).data(), t0[e * 4 + c].data(), sizeof(Vec3))) << e;
          EXPECT_EQ(0, std::memcmp(one.compressive.col(c).data(), c0[e * 4 + c].data(), sizeof(Vec3))) << e;
        }
      }
    }
}

// The corner outer products m(f+) - m(f-) and |f+| the split writes in its lanes are the
// scalar formulas' bits (outerOverNorm, Eigen's norm: the separation tensor every pass
// sums does not change), on a stretched, a compressed and a sheared body (the last
// mixes both signs; under compression sigma+ = 0, so f+ = 0 and m(f+) takes its 0 branch).
TEST(BlockedForceSplit, CornerOuterProductsAreTheScalarFormulasBits) {
  for (double stretch : {1.02, 0.97, 1.0}) {
    Material mat = testing::testMaterial(1e7, 0.3, 1000, 1.0, 1e-3);
    testing::GridSpec g;
    g.nx = 3, g.ny = 2, g.nz = 2;
    g.jitter = 0.2;
    TetMesh mesh = testing::buildGridMesh(g, mat);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
      const Vec3 x = mesh.material[n];
      mesh.world[n] = stretch == 1.0 ? Vec3(x.x() + 0.03 * x.y(), x.y(), x.z()) : Vec3(stretch * x);
      mesh.velocity[n] = 0.05 * Vec3(u(rng), u(rng), u(rng));
    }
    const std::size_t ne = mesh.elementCount();
    std::vector<int32_t> all(ne);
    for (std::size_t e = 0; e < ne; ++e) all[e] = int32_t(e);
    std::vector<Vec3> t(ne * 4), c(ne * 4);
    std::vector<CornerOuter> outer(ne * 4);
    blockedForceSplit(mesh, mat, true, all.data(), ne, true, t.data(), c.data(), outer.data());
    int zeroTensile = 0;
    const int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
    for (std::size_t k = 0; k < ne * 4; ++k) {
      const Mat3 want = outerOverNorm(t[k]) - outerOverNorm(c[k]);
      for (int e = 0; e < 6; ++e) {
        const double w = want(row[e], col[e]);
        EXPECT_EQ(0, std::memcmp(&w, &outer[k].entry[e], sizeof(double))) << "stretch " << stretch << ", corner " << k;
      }
      const double norm = t[k].norm();
      EXPECT_EQ(0, std::memcmp(&norm, &outer[k].tensileNorm, sizeof(double))) << "stretch " << stretch << ", corner " << k;
      zeroTensile += t[k].norm() == 0;
    }
    if (stretch < 1) EXPECT_EQ(zeroTensile, int(ne * 4)) << "compression: every f+ is 0";
    else EXPECT_EQ(zeroTensile, 0) << "stretch " << stretch;
  }
}

}  // namespace
}  // namespace fracture::sim
