// The stable Neo-Hookean model (sim/material.hpp, docs/method.md sec. 2): its force is
// minus the gradient of its energy, it agrees with St. Venant-Kirchhoff to first order
// in the strain, it pushes a flat or inverted tet back, it is rotation invariant,
// conserves momentum, and hands the fracture test S = F^-1 P.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>

#include "sim/block_stress.hpp"
#include "sim/internal_force.hpp"
#include "sim/separation_tensor.hpp"
#include "support/box_mesh.hpp"
#include "support/elastic_energy.hpp"

using namespace fracture;
using sim::Mat3;
using sim::Vec3;

namespace {

sim::Material neoHookean(double dampingTime = 0) {
  sim::Material m = test::testMaterial(1e6, 0.3, 1000, std::numeric_limits<double>::infinity(), dampingTime);
  m.model = sim::ElasticModel::StableNeoHookean;
  return m;
}

double maxNorm(const std::vector<Vec3>& f) {
  double s = 0;
  for (const Vec3& v : f) s = std::max(s, v.norm());
  return s;
}

// A 2x2x2 box (48 tets) of 0.1 m with every node moved by up to `amplitude` m.
sim::TetMesh jiggledBox(const sim::Material& mat, double amplitude, unsigned seed) {
  sim::TetMesh m = test::boxMesh(2, 2, 2, Vec3(0.1, 0.1, 0.1), mat);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (auto& x : m.world) x += Vec3(u(rng), u(rng), u(rng));
  return m;
}

// One tet: base in z = 0, apex at (0, 0, h) over node 0, so that moving the apex to
// height z gives F = diag(1, 1, z / h) and J = z / h.
sim::TetMesh oneTet(const sim::Material& mat, double h = 0.1) {
  sim::TetMesh mesh;
  for (const Vec3& c : {Vec3(0, 0, 0), Vec3(0.1, 0, 0), Vec3(0, 0.1, 0), Vec3(0, 0, h)}) mesh.addNode(c);
  mesh.elements = {{0, 1, 2, 3}};
  mesh.initialize(mat);
  return mesh;
}

// Central differences: error O(h^2 f''') + O(eps W / h); W ~ 1e2 J at these strains
// and coordinates ~0.1 m, so h = 1e-6 m puts both near 1e-8 of the largest force.
double worstGradientError(sim::TetMesh& m, const sim::Material& mat) { return test::forceGradientError(m, mat, 1e-6); }

}  // namespace

TEST(NeoHookean, ForceIsNegativeGradientOfEnergy) {
  const sim::Material mat = neoHookean();
  // Node moves of 0.03 m on 0.05 m elements: strains past 50%, some elements inverted.
  sim::TetMesh wild = jiggledBox(mat, 0.03, 3);
  EXPECT_LT(worstGradientError(wild, mat), 1e-6);
  // Moves of 0.01 m (strains to ~40%, none inverted), then mirrored: every element inverted.
  sim::TetMesh m = jiggledBox(mat, 0.01, 3);
  for (auto& x : m.world) x[2] = -x[2];
  double maxJ = -1e300;
  for (std::size_t e = 0; e < m.elementCount(); ++e) maxJ = std::max(maxJ, sim::deformationGradient(m, e).determinant());
  ASSERT_LT(maxJ, 0);  // all inverted
  EXPECT_LT(worstGradientError(m, mat), 1e-6);
}

TEST(NeoHookean, BlockedKernelMatchesScalarReference) {
  const sim::Material mat = neoHookean(1e-4);  // viscous too: the kernel's other path
  sim::TetMesh m = jiggledBox(mat, 0.03, 5);
  std::mt19937 rng(9);
  std::normal_distribution<double> n;
  for (auto& v : m.velocity) v = Vec3(n(rng), n(rng), n(rng));
  sim::ForceScratch s;
  std::vector<Vec3> fast(m.nodeCount(), Vec3::Zero()), ref(m.nodeCount(), Vec3::Zero());
  sim::addInternalForces(m, mat, s, fast);
  sim::addInternalForcesReference(m, mat, s, ref);
  double worst = 0;
  for (std::size_t i = 0; i < fast.size(); ++i) worst = std::max(worst, (fast[i] - ref[i]).norm());
  // Two orders of the same sums: a few ulp of the largest term.
  EXPECT_LT(worst / maxNorm(ref), 1e-13);
}

// Both laws linearize to lambda tr(eps) I + 2 mu eps, so their forces differ by O(strain^2)
// against forces O(strain): the relative difference is first order in the strain.
TEST(NeoHookean, AgreesWithStVenantKirchhoffToSecondOrderInTheStrain) {
  const sim::Material nh = neoHookean();
  const sim::Material stvk = test::testMaterial(1e6, 0.3);
  double rel[3];
  const double strains[3] = {1e-2, 1e-3, 1e-4};
  for (int k = 0; k < 3; ++k) {
    // Node moves of amplitude strain * 0.05 m (the element size): strains ~ `strain`.
    const sim::TetMesh m = jiggledBox(nh, strains[k] * 0.05, 11);
    const auto a = test::internalForces(m, nh), b = test::internalForces(m, stvk);
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    rel[k] = d / maxNorm(b);
    std::printf("strain %.0e: max |f_nh - f_stvk| / max |f| = %.3e\n", strains[k], rel[k]);
  }
  // First order: each tenfold smaller strain gives a tenfold smaller relative difference
  // (within 20%, the spread of the next order's share), and 1e-3 strain is within 1%.
  EXPECT_NEAR(rel[1] / rel[0], 0.1, 0.02);
  EXPECT_NEAR(rel[2] / rel[1], 0.1, 0.02);
  EXPECT_LT(rel[1], 1e-2);
}

// The rest stiffness is St. Venant-Kirchhoff's exactly (so the stable step's rest bound,
// sim/time_step.hpp, holds for both): the force differential at rest agrees.
TEST(NeoHookean, RestStiffnessEqualsStVenantKirchhoffs) {
  const sim::Material nh = neoHookean(), stvk = test::testMaterial(1e6, 0.3);
  sim::TetMesh m = test::boxMesh(2, 2, 2, Vec3(0.1, 0.1, 0.1), nh);
  std::mt19937 rng(13);
  std::normal_distribution<double> n;
  std::vector<Vec3> dx(m.nodeCount()), dv(m.nodeCount(), Vec3::Zero());
  for (auto& d : dx) d = Vec3(n(rng), n(rng), n(rng));
  sim::ForceScratch s;
  std::vector<Vec3> a(m.nodeCount(), Vec3::Zero()), b(m.nodeCount(), Vec3::Zero());
  sim::addInternalForceDifferential(m, nh, dx, dv, s, a);
  sim::addInternalForceDifferential(m, stvk, dx, dv, s, b);
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  EXPECT_LT(d / maxNorm(b), 1e-13);
}

// The Taylor scheme's jerk uses the force differential: against central differences of
// the blocked force at large strain (node moves 0.6 of the element size).
TEST(NeoHookean, ForceDifferentialMatchesFiniteDifferences) {
  const sim::Material mat = neoHookean();
  sim::TetMesh m = jiggledBox(mat, 0.03, 17);
  std::mt19937 rng(19);
  std::normal_distribution<double> n;
  std::vector<Vec3> dx(m.nodeCount()), dv(m.nodeCount(), Vec3::Zero());
  for (auto& d : dx) d = Vec3(n(rng), n(rng), n(rng));
  sim::ForceScratch s;
  std::vector<Vec3> df(m.nodeCount(), Vec3::Zero());
  sim::addInternalForceDifferential(m, mat, dx, dv, s, df);
  const double h = 1e-7;  // m per unit dx: O(h^2) truncation, O(eps f / h) rounding
  const auto x0 = m.world;
  for (std::size_t i = 0; i < x0.size(); ++i) m.world[i] = x0[i] + h * dx[i];
  const auto fp = test::internalForces(m, mat);
  for (std::size_t i = 0; i < x0.size(); ++i) m.world[i] = x0[i] - h * dx[i];
  const auto fm = test::internalForces(m, mat);
  double d = 0;
  for (std::size_t i = 0; i < df.size(); ++i) d = std::max(d, ((fp[i] - fm[i]) / (2 * h) - df[i]).norm());
  EXPECT_LT(d / maxNorm(df), 1e-6);
}

// A tet pressed flat (J = 0) and through (J < 0) is pushed back: the apex force points
// up with the value P = mu F + (lambda' (J - 1) - mu) cof gives, f_z = vol (lambda' (1 - J)
// + mu (1 - J)) / h for F = diag(1, 1, J). St. Venant-Kirchhoff gives zero at J = 0.
TEST(NeoHookean, PushesAFlatOrInvertedTetBack) {
  const sim::Material nh = neoHookean(), stvk = test::testMaterial(1e6, 0.3);
  const double h = 0.1;
  for (double j : {0.5, 0.1, 0.0, -0.5, -1.0}) {
    sim::TetMesh m = oneTet(nh, h);
    m.world[3] = Vec3(0, 0, j * h);
    const Vec3 f = test::internalForces(m, nh)[3];
    const double lamNH = nh.lambda + nh.mu;
    const double expected = m.volume[0] * (lamNH + nh.mu) * (1 - j) / h;
    EXPECT_GT(f[2], 0) << "J = " << j;
    EXPECT_NEAR(f[2], expected, 1e-12 * expected) << "J = " << j;
    EXPECT_LT(Vec3(f[0], f[1], 0).norm(), 1e-12 * expected) << "J = " << j;
    if (j == 0.0) {
      EXPECT_LT(std::abs(test::internalForces(m, stvk)[3][2]), 1e-12 * expected);  // the paper's law gives none
    }
  }
}

TEST(NeoHookean, RotationInvariant) {
  const sim::Material mat = neoHookean();
  sim::TetMesh m = jiggledBox(mat, 0.03, 23);
  const auto f = test::internalForces(m, mat);
  const double w = test::elasticEnergy(m, mat);
  const Mat3 r = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  for (auto& x : m.world) x = r * x;
  const auto fr = test::internalForces(m, mat);
  EXPECT_NEAR(test::elasticEnergy(m, mat), w, 1e-13 * w);
  double d = 0;
  for (std::size_t i = 0; i < f.size(); ++i) d = std::max(d, (fr[i] - r * f[i]).norm());
  EXPECT_LT(d / maxNorm(f), 1e-13);
}

// Internal forces sum to zero and have no moment, to rounding, also with inverted
// elements: linear and angular momentum are conserved.
TEST(NeoHookean, ConservesMomentumToRounding) {
  const sim::Material mat = neoHookean(1e-4);
  sim::TetMesh m = jiggledBox(mat, 0.04, 29);
  m.world[0] = m.world[13];  // a node dragged onto another: elements flat and inverted
  std::mt19937 rng(31);
  std::normal_distribution<double> n;
  for (auto& v : m.velocity) v = Vec3(n(rng), n(rng), n(rng));
  const auto f = test::internalForces(m, mat);
  Vec3 sum = Vec3::Zero(), moment = Vec3::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    sum += f[i];
    moment += m.world[i].cross(f[i]);
    scale += f[i].norm();
  }
  // Each sum adds ~100 terms of size `scale` / 27: a few hundred ulp of `scale`.
  EXPECT_LT(sum.norm(), 1e-13 * scale);
  EXPECT_LT(moment.norm(), 1e-13 * scale * 0.2);  // moment arms up to 0.2 m
}

// What the fracture test decomposes: S = F^-1 P, so eq. 27 with 2 S (the paper's sigma)
// is the force pass's force; for J below the floor the crushed direction reads
// compressive, never the exact S's tension for J < 0.
TEST(NeoHookean, HandsTheFractureTestTheSecondPiolaStress) {
  const sim::Material mat = neoHookean();
  sim::TetMesh m = jiggledBox(mat, 0.01, 37);
  sim::ForceScratch s;
  std::vector<Vec3> f(m.nodeCount(), Vec3::Zero());
  sim::addInternalForces(m, mat, s, f);
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const Mat3 F = sim::deformationGradient(m, e);
    ASSERT_GT(F.determinant(), sim::kStressJacobianFloor);
    const Mat3 P = sim::firstPiolaStress(F, Mat3::Zero(), mat);
    EXPECT_LT((F * sim::secondPiolaStress(F, Mat3::Zero(), mat) - P).norm(), 1e-12 * P.norm());
    const sim::ElementForceSplit split = sim::elementForceSplit(m, mat, e);
    for (int c = 0; c < 4; ++c)
      EXPECT_LT((split.tensile.col(c) + split.compressive.col(c) - s.cornerForce[e * 4 + c]).norm(),
                1e-11 * P.norm() * m.volume[e] * 40);  // |beta| ~ 40 /m
  }
  for (double j : {0.005, 0.0, -0.5}) {
    const Mat3 F = Eigen::Vector3d(1, 1, j).asDiagonal();
    const Eigen::Vector3d d = sim::secondPiolaStress(F, Mat3::Zero(), mat).diagonal();
    EXPECT_LT(d[2], -mat.lambda) << "J = " << j;  // the crushed axis: compressive, beyond lambda
  }
}

// The stable step's bound is the rest stiffness (sim/time_step.hpp). Under compression
// the Neo-Hookean tangent stiffness of one element stays within a stated factor of it;
// measured here for uniaxial and hydrostatic compression down to flat.
TEST(NeoHookean, CompressedStiffnessStaysNearTheRestBound) {
  const sim::Material mat = neoHookean();
  auto largestEigenvalue = [&](const Mat3& F) {
    sim::TetMesh m = oneTet(mat);
    const Mat3 d = F;
    for (std::size_t i = 0; i < 4; ++i) m.world[i] = d * m.material[i];
    Eigen::Matrix<double, 12, 12> k;
    const double h = 1e-7;
    for (int col = 0; col < 12; ++col) {
      const Vec3 x0 = m.world[col / 3];
      m.world[col / 3][col % 3] = x0[col % 3] + h;
      const auto fp = test::internalForces(m, mat);
      m.world[col / 3][col % 3] = x0[col % 3] - h;
      const auto fm = test::internalForces(m, mat);
      m.world[col / 3] = x0;
      for (int row = 0; row < 12; ++row) k(row, col) = -(fp[row / 3][row % 3] - fm[row / 3][row % 3]) / (2 * h);
    }
    const Eigen::Matrix<double, 12, 12> sym = 0.5 * (k + k.transpose());
    return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>>(sym).eigenvalues().maxCoeff();
  };
  const double rest = largestEigenvalue(Mat3::Identity());
  double worst = 0;
  for (double s : {0.8, 0.5, 0.2, 0.0}) {
    const double uni = largestEigenvalue(Eigen::Vector3d(1, 1, s).asDiagonal()) / rest;
    const double hydro = largestEigenvalue(Mat3::Identity() * std::cbrt(std::max(s, 1e-3))) / rest;
    std::printf("stretch %.1f: largest stiffness / rest, uniaxial %.3f, hydrostatic %.3f\n", s, uni, hydro);
    worst = std::max({worst, uni, hydro});
  }
  // Compression never stiffens this element past its rest stiffness (measured at most
  // 0.90 of it, uniaxially flat), so the rest bound of the step covers crushing.
  EXPECT_LT(worst, 1.0);
}
