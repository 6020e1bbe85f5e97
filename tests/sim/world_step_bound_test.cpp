// The automatic step's bound on the highest frequency, node by node (World::stableStepBound,
// sim/world.hpp): max over the free nodes of (E_n + C_n) against the largest generalized
// eigenvalue of the assembled stiffness, elements and contact springs, over the lumped masses.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <random>

#include "sim/internal_force.hpp"
#include "sim/structured_box.hpp"
#include "sim/world.hpp"
#include "support/one_body_world.hpp"
#include "support/test_material.hpp"

using namespace fracture;
using sim::Vec3;

namespace {

// Springs k_n (N/m) that hold single nodes to where they are: a contact's stiffness with
// Gershgorin rows k_n / m_n, added only where the springs are.
struct NodeSprings : sim::ExternalForce {
  std::vector<double> k;  // per node, N/m
  // The nodes in reach (markNodesInReach); empty: it cannot tell.
  std::vector<std::uint8_t> reach;
  std::string_view name() const override { return "springs"; }
  bool markNodesInReach(std::span<const sim::Body>, std::size_t, double, std::vector<std::uint8_t>& mark) const override {
    if (reach.empty()) return false;
    mark = reach;
    return true;
  }
  void addForces(std::span<const sim::Body>, double, sim::NodeForces&) override {}
  void addNodeOmegaSq(const sim::Body& body, std::vector<double>& rows) const override {
    for (std::size_t n = 0; n < k.size(); ++n) rows[n] += k[n] / body.mesh.mass[n];
  }
};

// A 3 x 2 x 2 box of 0.1 m cubes with its nodes moved at random by up to 0.2 of a cube, so
// its elements differ in stiffness, initialized at rest.
sim::TetMesh irregularBox(const sim::Material& m) {
  sim::TetMesh mesh = sim::structuredBox(3, 2, 2, Vec3(0.3, 0.2, 0.2));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] = mesh.material[n] += Vec3(u(rng), u(rng), u(rng));
  mesh.initialize(m);
  return mesh;
}

// The largest eigenvalue of M^-1 (K + K_springs), K the elements' stiffness at rest by
// central differences of the internal force (exact for St. Venant-Kirchhoff's linear
// part to the differences' rounding), 1/s^2.
double largestEigenvalue(const sim::World& w, const NodeSprings& springs) {
  const sim::Body& body = w.bodies[0];
  sim::TetMesh mesh = body.mesh;
  const std::size_t nn = mesh.nodeCount(), dofs = 3 * nn;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(dofs, dofs);
  sim::ForceScratch scratch;
  const double delta = 1e-7;
  for (std::size_t j = 0; j < dofs; ++j) {
    std::vector<Vec3> plus(nn, Vec3::Zero()), minus(nn, Vec3::Zero());
    mesh.world[j / 3][j % 3] += delta;
    sim::addInternalForces(mesh, body.materials(), scratch, plus);
    mesh.world[j / 3][j % 3] -= 2 * delta;
    sim::addInternalForces(mesh, body.materials(), scratch, minus);
    mesh.world[j / 3][j % 3] += delta;
    for (std::size_t i = 0; i < dofs; ++i) K(i, j) = -(plus[i / 3][i % 3] - minus[i / 3][i % 3]) / (2 * delta);
  }
  K = 0.5 * (K + K.transpose()).eval();
  Eigen::VectorXd mass(dofs);
  for (std::size_t i = 0; i < dofs; ++i) {
    K(i, i) += springs.k[i / 3];
    mass[i] = mesh.mass[i / 3];
  }
  // M^-1/2 K M^-1/2 has the same eigenvalues and is symmetric.
  const Eigen::VectorXd s = mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = s.asDiagonal() * K * s.asDiagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
}

struct SpringWorld {
  sim::World world;
  NodeSprings* springs;
  double stiffestElement;  // 1/s^2
  std::size_t stiffestNode;  // a corner of the stiffest element
  std::size_t farNode;       // the node farthest from it
};

SpringWorld springWorld() {
  const sim::Material m = test::testMaterial(1e6, 0.3, 1000);
  SpringWorld s{test::oneBodyWorld(irregularBox(m), m), nullptr, 0, 0, 0};
  auto springs = std::make_unique<NodeSprings>();
  s.springs = springs.get();
  s.world.externalForces.push_back(std::move(springs));
  const sim::TetMesh& mesh = s.world.bodies[0].mesh;
  s.springs->k.assign(mesh.nodeCount(), 0.0);
  const auto it = std::max_element(mesh.omegaSqBound.begin(), mesh.omegaSqBound.end());
  s.stiffestElement = *it;
  s.stiffestNode = static_cast<std::size_t>(mesh.elements[it - mesh.omegaSqBound.begin()][0]);
  double far = -1;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    const double d = (mesh.world[n] - mesh.world[s.stiffestNode]).norm();
    if (d > far) far = d, s.farNode = n;
  }
  return s;
}

}  // namespace

TEST(StepBound, NodeByNodeSumBoundsTheAssembledSystemAndBeatsTheSumOfLargest) {
  // A spring as stiff (per mass) as the stiffest element, on the node farthest from it,
  // and a soft one (a tenth) on every other node: the old bound was the sum of the
  // largest terms, 2 E; the node-by-node sum is E + 0.1 E at the stiffest element's
  // corners, or E plus the far node's own element bound E_far < E there.
  SpringWorld s = springWorld();
  const sim::TetMesh& mesh = s.world.bodies[0].mesh;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) s.springs->k[n] = 0.1 * s.stiffestElement * mesh.mass[n];
  s.springs->k[s.farNode] = s.stiffestElement * mesh.mass[s.farNode];
  s.world.initialize();
  const sim::StepBound b = s.world.stableStepBound();
  const double bound = b.omegaMax * b.omegaMax;
  const double exact = largestEigenvalue(s.world, *s.springs);
  // An upper bound: the differences' rounding is about 1e-9 of K (delta 1e-7 m on 0.1 m
  // elements at 1e6 Pa), far under the 1e-6 allowed.
  EXPECT_LE(exact, bound * (1 + 1e-6));
  // Below the old bound by E - E_far (or by 0.9 E).
  double farElements = 0;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int32_t n : mesh.elements[e])
      if (std::size_t(n) == s.farNode) farElements = std::max(farElements, mesh.omegaSqBound[e]);
  EXPECT_NEAR(bound, std::max(1.1 * s.stiffestElement, farElements + s.stiffestElement), 1e-12 * bound);
  double oldBound = 0;
  for (const sim::StepBoundTerm& t : s.world.stepBoundTerms(0)) oldBound += t.largest;
  EXPECT_NEAR(oldBound, 2 * s.stiffestElement, 1e-12 * oldBound);
  EXPECT_LT(bound, oldBound);
  std::printf("largest eigenvalue %.4e, node-by-node bound %.4e (%.3f of it), sum of largest %.4e (%.3f)\n", exact,
              bound, bound / exact, oldBound, oldBound / exact);
}

TEST(StepBound, ASpringAtTheStiffestElementGivesTheSumOfLargest) {
  // Where the largest terms meet at one node, the node-by-node sum is the old sum, and
  // still bounds the system.
  SpringWorld s = springWorld();
  s.springs->k[s.stiffestNode] = 2 * s.stiffestElement * s.world.bodies[0].mesh.mass[s.stiffestNode];
  s.world.initialize();
  const sim::StepBound b = s.world.stableStepBound();
  EXPECT_EQ(b.node, s.stiffestNode);
  EXPECT_NEAR(b.omegaMax * b.omegaMax, 3 * s.stiffestElement, 1e-12 * s.stiffestElement);
  EXPECT_LE(largestEigenvalue(s.world, *s.springs), b.omegaMax * b.omegaMax * (1 + 1e-6));
}

TEST(StepBound, FixedNodesDoNotBind) {
  // A stiff spring on a fixed node moves nothing: the bound is the free nodes' alone.
  SpringWorld s = springWorld();
  sim::TetMesh& mesh = s.world.bodies[0].mesh;
  mesh.fixed[s.farNode] = 1;
  s.springs->k[s.farNode] = 100 * s.stiffestElement * mesh.mass[s.farNode];
  s.world.initialize();
  const sim::StepBound b = s.world.stableStepBound();
  EXPECT_NE(b.node, s.farNode);
  EXPECT_NEAR(b.omegaMax * b.omegaMax, s.stiffestElement, 1e-12 * s.stiffestElement);
}

TEST(StepBound, InReachCountsAForceOnlyAtItsNodesInReach) {
  // Springs as stiff (per mass) as twice the stiffest element on every node, in reach at
  // the far node alone: the in-reach bound is the elements' E plus the springs there
  // only, max(E, E_far + 2 E), and it still bounds the system with the springs there
  // alone; nowhere in reach, it is the elements' alone; a force that cannot tell counts
  // everywhere (3 E, the Everywhere bound). The step follows it after every step.
  SpringWorld s = springWorld();
  const sim::TetMesh& mesh = s.world.bodies[0].mesh;
  const double E = s.stiffestElement;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) s.springs->k[n] = 2 * E * mesh.mass[n];
  s.world.contactBound = sim::ContactBound::InReach;
  s.world.initialize();
  EXPECT_NEAR(s.world.inReachStepBound().omegaMax * s.world.inReachStepBound().omegaMax, 3 * E, 1e-12 * E);
  EXPECT_NEAR(s.world.stableStepBound().omegaMax * s.world.stableStepBound().omegaMax, 3 * E, 1e-12 * E);

  s.springs->reach.assign(mesh.nodeCount(), 0);
  s.springs->reach[s.farNode] = 1;
  double farElements = 0;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int32_t n : mesh.elements[e])
      if (std::size_t(n) == s.farNode) farElements = std::max(farElements, mesh.omegaSqBound[e]);
  const sim::StepBound local = s.world.inReachStepBound();
  EXPECT_NEAR(local.omegaMax * local.omegaMax, std::max(E, farElements + 2 * E), 1e-12 * E);
  NodeSprings only;  // the same springs at the far node alone: what the bound must cover
  only.k.assign(mesh.nodeCount(), 0.0);
  only.k[s.farNode] = s.springs->k[s.farNode];
  EXPECT_LE(largestEigenvalue(s.world, only), local.omegaMax * local.omegaMax * (1 + 1e-6));

  std::fill(s.springs->reach.begin(), s.springs->reach.end(), std::uint8_t(0));
  const sim::StepBound alone = s.world.inReachStepBound();
  EXPECT_NEAR(alone.omegaMax * alone.omegaMax, E, 1e-12 * E);
  // Symplectic Euler's 2 / omega, after one step (the world refreshes it there).
  s.world.step();
  EXPECT_NEAR(s.world.timeStep(), sim::kDefaultSafetyFactor * 2 / std::sqrt(E), 1e-12 * s.world.timeStep());
  // Against the Everywhere step (3 E): sqrt(3) longer, to the search's 1e-13.
  EXPECT_NEAR(s.world.timeStep() / s.world.automaticStep(), std::sqrt(3.0), 1e-12);
}
