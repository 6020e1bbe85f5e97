// Separation tensor (eq. 32): a hand-computed case, frame invariance, rigid motion and
// thread-count independence.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <random>

#include "sim/separation_tensor.hpp"
#include "sim/tet_mesh.hpp"
#include <Eigen/Eigenvalues>
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

double maxAbs(const Mat3& a) { return a.cwiseAbs().maxCoeff(); }

// Two tetrahedra meeting only at node 0 (a bow-tie), both deformed by the same
// F = diag(1 + a, 1 - b, 1), with lambda = 0 and no damping:
//   Green strain E = diag(e, -g, 0),  e = ((1+a)^2 - 1)/2,  g = (1 - (1-b)^2)/2,
//   paper stress sigma = 2 S = 4 mu E = diag(4 mu e, -4 mu g, 0),
//   sigma+ = diag(4 mu e, 0, 0),  sigma- = diag(0, -4 mu g, 0).
// Tet A = (0, L e1, L e2, L e3): beta_0 = -(1,1,1)/L, vol = L^3/6. At node 0,
//   f_A = -(vol/2) F sigma beta_0 = (L^2/12) F sigma (1,1,1)
//   f+_A = c e1, f-_A = -d e2,  c = (L^2/12)(1+a) 4 mu e,  d = (L^2/12)(1-b) 4 mu g.
// Tet B = (0, -L e2, -L e1, -L e3) (positively oriented): beta_0 = +(1,1,1)/L, so
//   f+_B = -c e1, f-_B = +d e2.
// Then F+ = F- = 0 and eq. 32 gives zeta_0 = 1/2 (2 c e1 e1^T - 2 d e2 e2^T)
//   = diag(c, -d, 0).
// Every other node has one element, one force of each kind, so m(F+) = m(f+) and
// zeta = 0 there.
TEST(SeparationTensor, MatchesHandComputedBowTie) {
  const double L = 0.1, mu = 1e6, a = 0.01, b = 0.02;
  Material m;
  m.lambda = 0;
  m.mu = mu;
  m.density = 1000;
  m.toughness = 1;
  TetMesh mesh;
  const Vec3 corners[7] = {Vec3::Zero(), L * Vec3::UnitX(), L * Vec3::UnitY(), L * Vec3::UnitZ(),
                           -L * Vec3::UnitY(), -L * Vec3::UnitX(), -L * Vec3::UnitZ()};
  for (const Vec3& c : corners) mesh.addNode(c);
  mesh.elements = {{0, 1, 2, 3}, {0, 4, 5, 6}};
  mesh.initialize(m);
  const Mat3 F = Vec3(1 + a, 1 - b, 1).asDiagonal();
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] = F * mesh.material[n];

  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, m, scratch, zeta);

  const double e = ((1 + a) * (1 + a) - 1) / 2, g = (1 - (1 - b) * (1 - b)) / 2;
  const double c = L * L / 12 * (1 + a) * 4 * mu * e, d = L * L / 12 * (1 - b) * 4 * mu * g;
  const Mat3 expected = Vec3(c, -d, 0).asDiagonal();
  // 1e-12 relative to the entries (about 34 N): a few dozen roundings of doubles.
  EXPECT_LE(maxAbs(zeta[0] - expected), 1e-12 * c) << zeta[0];
  for (std::size_t n = 1; n < mesh.nodeCount(); ++n) EXPECT_LE(maxAbs(zeta[n]), 1e-12 * c) << "node " << n;

  const PrincipalValue p = largestEigenpair(zeta[0]);
  EXPECT_NEAR(p.value, c, 1e-12 * c);
  EXPECT_NEAR(std::abs(p.direction.x()), 1.0, 1e-12);  // the tensile axis e1

  // The per-node recomputation used after a remesh gives the same bits.
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    const Mat3 local = nodeSeparationTensor(mesh, m, static_cast<int32_t>(n));
    EXPECT_EQ(0, std::memcmp(local.data(), zeta[n].data(), sizeof(Mat3))) << "node " << n;
  }
}

// Pure compression of the same bow-tie: F = diag(1 - b, 1, 1) gives f-_A = -d' e1,
// f-_B = +d' e1 with d' = (L^2/12)(1-b) 4 mu g, F- = 0, so zeta_0 = -d' e1 e1^T:
// negative, never a failure.
TEST(SeparationTensor, IsNegativeUnderHandComputedCompression) {
  const double L = 0.1, mu = 1e6, b = 0.02;
  Material m;
  m.mu = mu;
  m.density = 1000;
  TetMesh mesh;
  const Vec3 corners[7] = {Vec3::Zero(), L * Vec3::UnitX(), L * Vec3::UnitY(), L * Vec3::UnitZ(),
                           -L * Vec3::UnitY(), -L * Vec3::UnitX(), -L * Vec3::UnitZ()};
  for (const Vec3& c : corners) mesh.addNode(c);
  mesh.elements = {{0, 1, 2, 3}, {0, 4, 5, 6}};
  mesh.initialize(m);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n].x() *= 1 - b;
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, m, scratch, zeta);
  const double g = (1 - (1 - b) * (1 - b)) / 2, d = L * L / 12 * (1 - b) * 4 * mu * g;
  const Mat3 expected = Vec3(-d, 0, 0).asDiagonal();
  EXPECT_LE(maxAbs(zeta[0] - expected), 1e-12 * d) << zeta[0];  // rounding, as above
}

// A deformed irregular mesh with random displacements and velocities (so shear, damping
// and mixed-sign stresses all enter).
struct DeformedMesh {
  Material material = testing::testMaterial(1e7, 0.3, 1000, 1.0, 1e-3);
  TetMesh mesh;
  DeformedMesh(int nx, int ny, int nz) {
    GridSpec g;
    g.nx = nx, g.ny = ny, g.nz = nz;
    g.jitter = 0.2;
    g.seed = 7;
    mesh = testing::buildGridMesh(g, material);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
      mesh.world[n] += 0.01 * g.h * Vec3(u(rng), u(rng), u(rng));  // strains of about 1%
      mesh.velocity[n] = 0.1 * Vec3(u(rng), u(rng), u(rng));       // m/s
    }
  }
};

TEST(SeparationTensor, RotatesWithTheWorldFrame) {
  DeformedMesh d(3, 2, 2);
  SeparationScratch scratch;
  std::vector<Mat3> zeta, rotated;
  separationTensors(d.mesh, d.material, scratch, zeta);
  const Mat3 Q = testing::arbitraryRotation();
  const Vec3 shift(1.5, -2, 0.25);
  for (std::size_t n = 0; n < d.mesh.nodeCount(); ++n) {
    d.mesh.world[n] = Q * d.mesh.world[n] + shift;
    d.mesh.velocity[n] = Q * d.mesh.velocity[n];
  }
  separationTensors(d.mesh, d.material, scratch, rotated);
  double scale = 0;
  for (const Mat3& z : zeta) scale = std::max(scale, maxAbs(z));
  ASSERT_GT(scale, 0);
  for (std::size_t n = 0; n < zeta.size(); ++n) {
    // 1e-9 of the largest entry: the rotated positions carry rounding of order 1e-16 m
    // on a 1e-3 m displacement, amplified by the strain's subtraction of I.
    EXPECT_LE(maxAbs(rotated[n] - Q * zeta[n] * Q.transpose()), 1e-9 * scale) << "node " << n;
  }
}

TEST(SeparationTensor, VanishesUnderRigidMotion) {
  DeformedMesh d(3, 2, 2);
  SeparationScratch scratch;
  std::vector<Mat3> deformed, rigid;
  separationTensors(d.mesh, d.material, scratch, deformed);
  double scale = 0;
  for (const Mat3& z : deformed) scale = std::max(scale, maxAbs(z));
  const Mat3 Q = testing::arbitraryRotation();
  const Vec3 omega(2, -1, 3), v0(0.5, 0, -1), shift(0.3, 0.2, 0.1);  // rad/s, m/s, m
  for (std::size_t n = 0; n < d.mesh.nodeCount(); ++n) {
    d.mesh.world[n] = Q * d.mesh.material[n] + shift;
    d.mesh.velocity[n] = v0 + omega.cross(d.mesh.world[n] - shift);
  }
  separationTensors(d.mesh, d.material, scratch, rigid);
  // Rigid motion leaves only rounding in E (1e-16) and Edot, against about 1e-2 of
  // strain in the deformed state: 1e-10 of that state's scale is a wide margin.
  for (std::size_t n = 0; n < rigid.size(); ++n) EXPECT_LE(maxAbs(rigid[n]), 1e-10 * scale) << "node " << n;
}

TEST(SeparationTensor, IsBitIdenticalForOneAndTwoThreads) {
  DeformedMesh d(12, 4, 4);  // 1152 elements: several parallel chunks of 256
  SeparationScratch scratch;
  std::vector<Mat3> one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    separationTensors(d.mesh, d.material, scratch, one);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    separationTensors(d.mesh, d.material, scratch, two);
  }
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(0, std::memcmp(one.data(), two.data(), one.size() * sizeof(Mat3)));  // exact: same sums in the same order
}

TEST(SeparationTensor, TensileAndCompressivePartsSumToTheStress) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    Mat3 a;
    for (int i = 0; i < 9; ++i) a.data()[i] = u(rng);
    const Mat3 sigma = 1e6 * (a + a.transpose());
    const StressSplit s = splitStress(sigma);
    // 1e-9 of a 1e6 Pa stress, a margin over the closed-form solver's backward error.
    EXPECT_LE(maxAbs(s.tensile + s.compressive - sigma), 1e-3);
    Eigen::SelfAdjointEigenSolver<Mat3> plus(s.tensile), minus(s.compressive);
    EXPECT_GE(plus.eigenvalues().minCoeff(), -1e-3);   // positive semidefinite, to the same rounding
    EXPECT_LE(minus.eigenvalues().maxCoeff(), 1e-3);   // negative semidefinite
  }
}

// The screen never hides a node that could fail: wherever it skips a node, the exact
// largest eigenvalue is below the threshold, and where it computes, the bits agree.
TEST(SeparationTensor, ScreenIsConservativeAndExact) {
  DeformedMesh d(6, 3, 3);
  SeparationScratch full, screened;
  std::vector<Mat3> exact, partial;
  std::vector<uint8_t> computed;
  separationTensors(d.mesh, d.material, full, exact);
  double peak = 0;
  for (const Mat3& z : exact) peak = std::max(peak, largestEigenpair(z).value);
  ASSERT_GT(peak, 0);
  int skipped = 0, kept = 0;
  for (double fraction : {0.05, 0.3, 0.7, 1.2}) {
    const double threshold = fraction * peak;
    screenedSeparationTensors(d.mesh, d.material, threshold, screened, partial, computed);
    for (std::size_t n = 0; n < exact.size(); ++n) {
      if (computed[n]) {
        ++kept;
        EXPECT_EQ(0, std::memcmp(partial[n].data(), exact[n].data(), sizeof(Mat3))) << "node " << n;
      } else {
        ++skipped;
        EXPECT_LE(largestEigenpair(exact[n]).value, threshold) << "node " << n;  // a proven bound: no tolerance
      }
    }
  }
  EXPECT_GT(skipped, 0);  // the screen does skip work at the higher thresholds
  EXPECT_GT(kept, 0);     // and keeps the nodes near the peak at the lower ones
}

// Repeated eigenvalues (uniaxial and hydrostatic states) have no unique eigenvectors; the
// split must still be the spectral one: sigma+ = Q max(0, D) Q^T.
TEST(SeparationTensor, SplitsRepeatedEigenvaluesExactly) {
  const Mat3 Q = testing::arbitraryRotation();
  const Vec3 cases[] = {{2, 2, -1}, {-1, 3, 3}, {1, 1, 1}, {-1, -1, -1}, {0, 0, 0}, {5, 0, 0}, {0, 0, -5}};
  for (const Vec3& d : cases) {
    const Mat3 sigma = 1e6 * Q * d.asDiagonal() * Q.transpose();
    const StressSplit s = splitStress(sigma);
    const Mat3 plus = 1e6 * Q * d.cwiseMax(0.0).asDiagonal() * Q.transpose();
    const Mat3 minus = 1e6 * Q * d.cwiseMin(0.0).asDiagonal() * Q.transpose();
    // 1e-8 of the largest principal stress: the closed-form 3x3 solver (computeDirect)
    // loses digits when eigenvalues coincide (2e-9 observed), far below any decision
    // against a toughness; the iterative solver would reach 1e-15 at 1.6x the cost.
    const double tol = 1e-8 * 1e6 * std::max(1.0, d.cwiseAbs().maxCoeff());
    EXPECT_LE(maxAbs(s.tensile - plus), tol) << d.transpose();
    EXPECT_LE(maxAbs(s.compressive - minus), tol) << d.transpose();
  }
}

}  // namespace
}  // namespace fracture::sim
