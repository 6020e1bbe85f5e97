// Bodies of several materials (sim/material.hpp Materials, TetMesh::materialIndex): the
// force pass gives each element its own material's arithmetic, a bar of two halves has
// the series stiffness, splits keep materials, a node takes the smaller threshold, and
// runs stay bit-identical across thread counts and through a checkpoint.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>
#include <random>

#include "sim/fracture.hpp"
#include "sim/fracture_threshold.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/remesh.hpp"
#include "sim/separation_tensor.hpp"
#include "sim/state_archive.hpp"
#include "sim/surface.hpp"
#include "sim/world.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;
constexpr double kInf = std::numeric_limits<double>::infinity();

// A bar of nx x ny x nz cubes of edge h along x; elements with centroid x below
// `interface` get material 0 (the body's), the others material 1.
Body twoMaterialBar(const GridSpec& g, const Material& left, const Material& right, double interface) {
  Body body;
  body.name = "bar";
  body.material = left;
  body.regionMaterials = {right};
  body.mesh = testing::buildGridMesh(g, left);
  TetMesh& m = body.mesh;
  m.materialIndex.assign(m.elementCount(), 0);
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const Tet& t = m.elements[e];
    const double x = 0.25 * (m.material[t[0]] + m.material[t[1]] + m.material[t[2]] + m.material[t[3]]).x();
    m.materialIndex[e] = x < interface ? 0 : 1;
  }
  m.initialize(body.materials());
  return body;
}

GridSpec bar(int nx = 8) {
  GridSpec g;
  g.nx = nx, g.ny = 2, g.nz = 2;
  g.h = 0.05;
  return g;
}

void deformRandomly(TetMesh& m, double size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-size, size);
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    m.world[n] += Vec3(u(rng), u(rng), u(rng));
    m.velocity[n] = Vec3(u(rng), u(rng), u(rng)) * 100;
  }
}

// Each element of a two-material body gets the corner forces (to the bit) that a body
// entirely of its material computes for it: the mixed blocks run once per material.
TEST(MultiMaterial, EachElementGetsItsOwnMaterialsForces) {
  const Material soft = testing::testMaterial(1e6, 0.25, 1000, kInf, 1e-3);
  Material stiff = testing::testMaterial(3e7, 0.3, 2500, kInf, 0);  // elastic only
  stiff.model = ElasticModel::StableNeoHookean;                     // and another law
  GridSpec g = bar(7);  // 168 elements: blocks of 8 straddle the interface
  g.jitter = 0.2;
  Body body = twoMaterialBar(g, soft, stiff, 0.17);
  deformRandomly(body.mesh, 0.004, 3);
  std::vector<Vec3> f(body.mesh.nodeCount(), Vec3::Zero());
  addInternalForces(body.mesh, body.materials(), body.scratch, f);
  const std::vector<Vec3> mixed = body.scratch.cornerForce;
  int counted[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    TetMesh alone = body.mesh;
    alone.materialIndex.clear();
    ForceScratch s;
    std::vector<Vec3> fk(alone.nodeCount(), Vec3::Zero());
    addInternalForces(alone, k == 0 ? soft : stiff, s, fk);
    for (std::size_t e = 0; e < alone.elementCount(); ++e) {
      if (body.mesh.elementMaterial(e) != std::size_t(k)) continue;
      ++counted[k];
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(0, std::memcmp(s.cornerForce[e * 4 + c].data(), mixed[e * 4 + c].data(), sizeof(Vec3)))
            << "element " << e << " corner " << c;
    }
  }
  EXPECT_GT(counted[0], 20);
  EXPECT_GT(counted[1], 20);
  // The scalar reference agrees to rounding (its different order of operations).
  std::vector<Vec3> ref(body.mesh.nodeCount(), Vec3::Zero());
  ForceScratch rs;
  addInternalForcesReference(body.mesh, body.materials(), rs, ref);
  double scale = 0, diff = 0;
  for (std::size_t n = 0; n < f.size(); ++n) scale = std::max(scale, ref[n].norm()), diff = std::max(diff, (f[n] - ref[n]).norm());
  EXPECT_LT(diff, 1e-11 * scale);
}

// The screen before the decomposition bounds each element with its own material: it
// never clears a node whose exact v+ exceeds the threshold, and the nodes it keeps get
// the exact zeta.
TEST(MultiMaterial, TheSeparationScreenStaysConservative) {
  const Material soft = testing::testMaterial(1e6, 0.25, 1000, 1.0, 1e-3);
  const Material stiff = testing::testMaterial(3e7, 0.3, 2500, 1.0, 0);
  GridSpec g = bar(7);
  g.jitter = 0.2;
  Body body = twoMaterialBar(g, soft, stiff, 0.17);
  deformRandomly(body.mesh, 0.002, 5);
  SeparationScratch scratch;
  std::vector<Mat3> exact, screened;
  std::vector<uint8_t> computed;
  separationTensors(body.mesh, body.materials(), scratch, exact);
  std::vector<double> peak;
  for (const Mat3& z : exact) peak.push_back(largestEigenpair(z).value);
  std::vector<double> sorted = peak;
  std::sort(sorted.begin(), sorted.end());
  const double threshold = sorted[sorted.size() / 2];
  screenedSeparationTensors(body.mesh, body.materials(), threshold, scratch, screened, computed);
  int kept = 0;
  for (std::size_t n = 0; n < peak.size(); ++n) {
    if (peak[n] > threshold) {
      EXPECT_TRUE(computed[n]) << n;
    }
    if (!computed[n]) continue;
    ++kept;
    EXPECT_LE((screened[n] - exact[n]).norm(), 1e-12 * exact[n].norm() + 1e-300) << n;
  }
  EXPECT_GE(kept, int(peak.size() / 2) - 1);
}

// Lumped masses use each element's density (eq. 25 per element): the total is
// rho_1 V_1 + rho_2 V_2.
TEST(MultiMaterial, LumpedMassUsesEachElementsDensity) {
  const Material a = testing::testMaterial(1e6, 0.25, 1000), b = testing::testMaterial(1e6, 0.25, 3000);
  const Body body = twoMaterialBar(bar(8), a, b, 0.1);  // 2 of 8 cubes of a
  const double cube = 0.05 * 0.05 * 0.05;
  EXPECT_NEAR(body.mesh.totalMass(), 4 * cube * (2 * 1000 + 6 * 3000), 1e-12 * body.mesh.totalMass());
  EXPECT_TRUE(checkMeshInvariants(body.mesh, referenceOf(body.mesh, body.materials())).empty());
}

// A bar of a stiff and a soft half, the left face clamped and the right one pulled along
// x by delta, solved statically (Newton on the running force pass, the tangent from
// addInternalForceDifferential): its stiffness P / delta is the series stiffness
//   1/k = L1 / (E1 A) + L2 / (E2 A).
// With nu = 0 the exact solution is a uniform strain in each half, which linear tets on
// this grid (the interface on a grid plane) represent exactly: the discretisation adds
// nothing, and St. Venant-Kirchhoff departs from linear elasticity by a relative amount
// of the order of the strain, 1e-6 here. Tolerance 1e-5 relative.
TEST(MultiMaterial, ABarOfTwoHalvesHasTheSeriesStiffness) {
  const double e1 = 2e7, e2 = 1e6;
  const Material stiff = testing::testMaterial(e1, 0.0), soft = testing::testMaterial(e2, 0.0);
  const GridSpec g = bar(8);
  const double length = g.nx * g.h, area = (g.ny * g.h) * (g.nz * g.h);
  Body body = twoMaterialBar(g, stiff, soft, 0.5 * length);  // L1 = L2 = L/2 (no centroid on it)
  TetMesh& m = body.mesh;
  const double delta = 1e-6 * length;
  // Unknowns: every dof of nodes off both ends, and y, z of the pulled end.
  std::vector<int> dof;  // node * 3 + axis
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const double x = m.material[n].x();
    if (x < 1e-9) continue;
    const bool pulled = x > length - 1e-9;
    if (pulled) m.world[n].x() += delta;
    for (int a = pulled ? 1 : 0; a < 3; ++a) dof.push_back(int(n) * 3 + a);
  }
  const int nd = int(dof.size());
  const std::vector<Vec3> zero(m.nodeCount(), Vec3::Zero());
  auto residual = [&] {
    std::vector<Vec3> f(m.nodeCount(), Vec3::Zero());
    addInternalForces(m, body.materials(), body.scratch, f);
    return f;
  };
  for (int it = 0; it < 3; ++it) {
    Eigen::MatrixXd k(nd, nd);
    for (int j = 0; j < nd; ++j) {
      std::vector<Vec3> dx = zero, df = zero;
      dx[dof[j] / 3][dof[j] % 3] = 1;
      addInternalForceDifferential(m, body.materials(), dx, zero, body.scratch, df);
      for (int i = 0; i < nd; ++i) k(i, j) = -df[dof[i] / 3][dof[i] % 3];
    }
    const std::vector<Vec3> f = residual();
    Eigen::VectorXd r(nd);
    for (int i = 0; i < nd; ++i) r[i] = f[dof[i] / 3][dof[i] % 3];
    const Eigen::VectorXd du = k.ldlt().solve(r);
    for (int i = 0; i < nd; ++i) m.world[dof[i] / 3][dof[i] % 3] += du[i];
  }
  const std::vector<Vec3> f = residual();
  double pull = 0;  // the reaction the pulled face needs: minus the internal force on it
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (m.material[n].x() > length - 1e-9) pull -= f[n].x();
  const double series = area / (0.5 * length / e1 + 0.5 * length / e2);
  EXPECT_NEAR(pull / delta, series, 1e-5 * series);
  // Not either material alone (soft alone: E2 A / L, half the series value here).
  EXPECT_GT(pull / delta, 1.5 * e2 * area / length);
}

// A node's threshold is the smallest its elements' materials give: interface nodes
// take the weaker side's.
TEST(MultiMaterial, AnInterfaceNodeTakesTheSmallerThreshold) {
  const Material weak = testing::testMaterial(1e6, 0.25, 1000, 10.0), strong = testing::testMaterial(1e6, 0.25, 1000, 40.0);
  const Body body = twoMaterialBar(bar(4), strong, weak, 0.1);  // interface at x = 0.1
  int interface = 0;
  for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) {
    const double x = body.mesh.material[n].x(), tau = nodeThreshold(body.mesh, body.materials(), int32_t(n));
    if (x < 0.1 - 1e-9)
      EXPECT_EQ(tau, 40.0);
    else
      EXPECT_EQ(tau, 10.0);
    interface += std::abs(x - 0.1) < 1e-9;
  }
  EXPECT_EQ(interface, 9);
  EXPECT_FALSE(uniformThreshold(body.materials()));
  NodeThresholds t;
  t.refresh(body.mesh, body.materials());
  ASSERT_NE(t.perNode(), nullptr);
}

// Elements a split creates inherit their parent's material.
TEST(MultiMaterial, ASplitKeepsEachElementsMaterial) {
  const Material a = testing::testMaterial(1e6, 0.25, 1000), b = testing::testMaterial(4e6, 0.3, 2000);
  GridSpec g = bar(4);
  g.jitter = 0.15;
  Body body = twoMaterialBar(g, a, b, 0.1);
  TetMesh& m = body.mesh;
  const MeshReference ref = referenceOf(m, body.materials());
  int created = 0;
  for (int32_t node = 0; node < int32_t(m.nodeCount()); node += 5) {
    const std::vector<uint8_t> before = m.materialIndex;
    const NodeSplit s = splitNode(m, body.materials(), node, Vec3(1, 0.3, -0.2).normalized());
    if (!s.split) continue;
    ASSERT_EQ(m.materialIndex.size(), m.elementCount());
    for (std::size_t i = 0; i < s.touchedElements.size(); ++i) {
      EXPECT_EQ(m.materialIndex[s.touchedElements[i]], before[s.parentElements[i]]);
      created += std::size_t(s.touchedElements[i]) >= before.size();
    }
  }
  EXPECT_GT(created, 10);
  const auto violations = checkMeshInvariants(m, ref);  // masses per element density
  EXPECT_TRUE(violations.empty()) << violations.front();
}

// A two-material bar pulled at one end until it cracks: a weak half (tau) and a strong
// half (3 tau). Cracks run only through nodes that touch the weak half, elements keep
// their material through the splits, and the run is the same bits for 1 and 2 threads
// and through a checkpoint.
struct PulledTwoMaterialBar {
  World world;
  FractureStage* stage = nullptr;
  double length;
  static constexpr double kSpeed = 0.2;  // m/s at the pulled end

  explicit PulledTwoMaterialBar(double toughness) {
    const GridSpec g = bar(8);
    length = g.nx * g.h;
    const Material weak = testing::testMaterial(1e6, 0.25, 1000, toughness, 2e-4);
    const Material strong = testing::testMaterial(1e6, 0.25, 1000, 3 * toughness, 2e-4);
    Body body = twoMaterialBar(g, weak, strong, 0.5 * length);
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) {
      const double x = body.mesh.material[n].x();
      if (x < 1e-9 || x > length - 1e-9) body.mesh.fixed[n] = 1;
    }
    world.bodies.push_back(std::move(body));
    world.gravity = Vec3::Zero();
    auto stage = std::make_unique<FractureStage>(FractureSettings{});
    this->stage = stage.get();
    world.postStepStages.push_back(std::move(stage));
    world.monitor.runawayFactor = 1e30;  // the driven end pumps energy in on purpose
    world.initialize();
  }
  void step() {
    TetMesh& m = world.bodies[0].mesh;
    const double h = world.timeStep();
    for (std::size_t n = 0; n < m.nodeCount(); ++n)
      if (m.fixed[n] && m.material[n].x() > length / 2) {
        m.world[n].x() += h * kSpeed;
        m.velocity[n] = Vec3(kSpeed, 0, 0);
      }
    world.step();
  }
  std::uint64_t hash() const {
    StateWriter out;
    world.saveState(out);
    return fnv1a64(out.bytes());
  }
};

// The separation eigenvalue at the bar's nodes under a uniform static stretch `strain`.
double stretchedSeparation(double strain) {
  const GridSpec g = bar(8);
  TetMesh mesh = testing::buildGridMesh(g, testing::testMaterial());
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n].x() += strain * mesh.material[n].x();
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, testing::testMaterial(), scratch, zeta);
  double best = 0;
  for (const Mat3& z : zeta) best = std::max(best, largestEigenpair(z).value);
  return best;
}

constexpr int kSteps = 400;

TEST(MultiMaterial, APulledBarCracksInItsWeakHalf) {
  PulledTwoMaterialBar b(stretchedSeparation(2e-3));  // the weak half fails near 0.2% strain
  for (int k = 0; k < kSteps; ++k) b.step();
  const TetMesh& m = b.world.bodies[0].mesh;
  // It cracked (a split along the grid's faces adds no elements, only fracture faces).
  ASSERT_GT(b.stage->total().nodesSplit, 0);
  // Children lie inside their parents, and no element straddles the interface (a grid
  // plane): every element's material is still the one its centroid's half says.
  int crackFaces = 0, weakCrackFaces = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const Tet& t = m.elements[e];
    const double x = 0.25 * (m.material[t[0]] + m.material[t[1]] + m.material[t[2]] + m.material[t[3]]).x();
    EXPECT_EQ(m.elementMaterial(e), x < b.length / 2 ? 0u : 1u) << e;
  }
  // Fracture faces (sim/surface.hpp): each is a weak element's, or a strong element's on
  // the interface plane (a crack along the interface has a face on either side).
  for (const BoundaryFace& f : boundaryFaces(m)) {
    if (!f.fracture) continue;
    ++crackFaces;
    bool onWeakSide = true;
    for (int32_t v : f.nodes) onWeakSide = onWeakSide && m.material[v].x() <= b.length / 2 + 1e-9;
    weakCrackFaces += onWeakSide;
  }
  ASSERT_GT(crackFaces, 0);
  EXPECT_EQ(weakCrackFaces, crackFaces);
}

TEST(MultiMaterial, APulledTwoMaterialBarIsTheSameBitsForOneAndTwoThreads) {
  const double tau = stretchedSeparation(2e-3);
  auto run = [&](int threads) {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
    PulledTwoMaterialBar b(tau);
    for (int k = 0; k < kSteps; ++k) b.step();
    EXPECT_GT(b.stage->total().nodesSplit, 0);  // it cracked
    return b.hash();
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(MultiMaterial, AResumedTwoMaterialRunEndsInTheSameState) {
  const double tau = stretchedSeparation(2e-3);
  PulledTwoMaterialBar whole(tau), first(tau), resumed(tau);
  for (int k = 0; k < kSteps; ++k) whole.step();
  for (int k = 0; k < kSteps / 2; ++k) first.step();
  StateWriter out;
  first.world.saveState(out);
  StateReader in(out.bytes(), "test");
  resumed.world.loadState(in);
  for (int k = kSteps / 2; k < kSteps; ++k) resumed.step();
  EXPECT_EQ(resumed.world.bodies[0].mesh.materialIndex, whole.world.bodies[0].mesh.materialIndex);
  EXPECT_EQ(resumed.hash(), whole.hash());
}

}  // namespace
}  // namespace fracture::sim
