// The imex solve's damping operator (sim/damping_operator.hpp): it is the force
// kernel's viscous force with F cached, so it must give addViscousForces' numbers, be
// symmetric and positive definite on non-rigid velocities, and its corner blocks must
// be the diagonal blocks of D that the preconditioner inverts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/damping_operator.hpp"
#include "sim/internal_force.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;
using sim::Vec3;

namespace {

sim::Material clay() {
  sim::Material m;
  m.name = "clay";
  m.lambda = 2.65e6, m.mu = 3.97e6, m.phi = 264, m.psi = 397, m.density = 1013;
  return m;
}

std::vector<Vec3> randomField(std::size_t n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Vec3> v(n);
  for (auto& x : v) x = Vec3(u(rng), u(rng), u(rng));
  return v;
}

// A clay block, 7 x 3 x 3 cubes (378 elements: the last block of 8 is partly padding),
// positions perturbed by 5% of a cube so F is far from a rotation.
sim::TetMesh deformedBlock(const sim::Materials& m) {
  sim::TetMesh mesh = sim::structuredBox(7, 3, 3, Vec3(0.14, 0.06, 0.06));
  mesh.initialize(m);
  const auto d = randomField(mesh.nodeCount(), 3, 1e-3);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += d[n];
  return mesh;
}

// -D p gathered at the nodes, through the operator.
struct Operator {
  const sim::TetMesh& mesh;
  sim::ElementBlocks blocks;
  sim::DampingOperator d;
  std::vector<double> cornerBlock;
  Operator(const sim::TetMesh& m, const sim::Materials& mats) : mesh(m) {
    blocks.build(m);
    cornerBlock.resize(m.elementCount() * 24);
    d.prepare(m, mats, blocks, cornerBlock.data());
  }
  std::vector<Vec3> force(const std::vector<Vec3>& p) const {
    std::vector<Vec3> corner(mesh.elementCount() * 4);
    d.apply(blocks, p.data(), corner.data());
    std::vector<Vec3> f(mesh.nodeCount(), Vec3::Zero());
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) f[n] += corner[mesh.incidence[k]];
    return f;
  }
};

double dot(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i].dot(b[i]);
  return s;
}

// Checks that the operator gives addViscousForces' forces on `mesh`.
void expectSameAsTheForceKernel(const sim::TetMesh& mesh, const sim::Materials& mats) {
  const Operator op(mesh, mats);
  const auto p = randomField(mesh.nodeCount(), 7, 0.1);
  const auto f = op.force(p);
  sim::ForceScratch scratch;
  std::vector<Vec3> ref(mesh.nodeCount(), Vec3::Zero());
  sim::addViscousForces(mesh, mats, p, scratch, ref);
  double scale = 0, worst = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) scale = std::max(scale, ref[n].norm());
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) worst = std::max(worst, (f[n] - ref[n]).norm());
  ASSERT_GT(scale, 0);
  // Same F (laneStress's own lines), same viscous lines in the same order, same
  // incidence-order gather, no fused multiply-add (wide_vector_clones.hpp): the same
  // doubles. Reported as a relative difference so a failure says how far apart.
  EXPECT_EQ(worst / scale, 0.0);
}

}  // namespace

TEST(DampingOperator, GivesTheForceKernelsViscousForce) {
  const sim::Material m = clay();
  expectSameAsTheForceKernel(deformedBlock(m), m);
}

TEST(DampingOperator, GivesTheForceKernelsViscousForceWithSeveralMaterialsAndModels) {
  // Two materials scattered element by element, so most blocks mix them: clay, and a
  // stable Neo-Hookean material with other viscous moduli (its viscous term is the same
  // F Sv, internal_force.hpp).
  const sim::Material a = clay();
  sim::Material b = clay();
  b.name = "other", b.model = sim::ElasticModel::StableNeoHookean, b.phi = 50, b.psi = 900;
  const std::vector<sim::Material> more = {b};
  const sim::Materials mats(a, more);
  sim::TetMesh mesh = sim::structuredBox(7, 3, 3, Vec3(0.14, 0.06, 0.06));
  std::mt19937 rng(5);
  mesh.materialIndex.resize(mesh.elementCount());
  for (auto& k : mesh.materialIndex) k = rng() % 2;
  mesh.initialize(mats);
  const auto d = randomField(mesh.nodeCount(), 3, 1e-3);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += d[n];
  expectSameAsTheForceKernel(mesh, mats);
}

TEST(DampingOperator, IsSymmetricAndPositiveOnNonRigidVelocities) {
  const sim::Material m = clay();
  const sim::TetMesh mesh = deformedBlock(m);
  const Operator op(mesh, m);
  const auto p = randomField(mesh.nodeCount(), 8, 1.0), q = randomField(mesh.nodeCount(), 9, 1.0);
  auto applyD = [&](const std::vector<Vec3>& v) {
    auto f = op.force(v);
    for (auto& x : f) x = -x;
    return f;
  };
  const auto Dp = applyD(p), Dq = applyD(q);
  const double pDp = dot(p, Dp), qDq = dot(q, Dq);
  EXPECT_GT(pDp, 0);
  EXPECT_GT(qDq, 0);
  // p.Dq and q.Dp are sums of ~1e3 element terms of either sign, each exact to ~1e-16
  // relative: they agree to 1e-12 of sqrt(p.Dp q.Dq) (Cauchy-Schwarz bounds |p.Dq|).
  EXPECT_NEAR(dot(p, Dq), dot(q, Dp), 1e-12 * std::sqrt(pDp * qDq));
}

TEST(DampingOperator, CornerBlocksAreTheDiagonalBlocksOfD) {
  // Column i of node n's diagonal block is (D e_i)_n for the velocity e_i at node n
  // alone. The corner blocks summed over the node's elements must give it, to rounding
  // (1e-12 of the block's largest entry: a few terms of one sign per entry).
  const sim::Material m = clay();
  const sim::TetMesh mesh = deformedBlock(m);
  const Operator op(mesh, m);
  for (std::size_t n : {std::size_t(0), mesh.nodeCount() / 2, mesh.nodeCount() - 1}) {
    double s[6] = {0, 0, 0, 0, 0, 0};
    for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k)
      for (int i = 0; i < 6; ++i) s[i] += op.cornerBlock[std::size_t(mesh.incidence[k]) * 6 + i];
    sim::Mat3 block;
    block << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
    sim::Mat3 column;
    for (int i = 0; i < 3; ++i) {
      std::vector<Vec3> e(mesh.nodeCount(), Vec3::Zero());
      e[n][i] = 1;
      column.col(i) = -op.force(e)[n];
    }
    EXPECT_LE((block - column).cwiseAbs().maxCoeff(), 1e-12 * column.cwiseAbs().maxCoeff()) << "node " << n;
    EXPECT_GT(block.determinant(), 0) << "node " << n;  // each node's block is positive definite
  }
}
