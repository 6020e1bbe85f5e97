// Mesh-objective failure thresholds (sim/fracture_threshold.hpp, docs/toughness.md): the
// model's premise (v+ = s A_n(d) under a uniform uniaxial stress s), its scaling with the
// mesh, a bar that breaks at the strength given at two mesh sizes, and the per-node cache
// staying equal to a fresh computation through remeshing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/body.hpp"
#include "sim/fracture.hpp"
#include "sim/fracture_threshold.hpp"
#include "sim/separation_tensor.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

constexpr double kYoungs = 1e7, kPoisson = 0.25;

Material strengthMaterial(double strength) {
  Material m = testing::testMaterial(kYoungs, kPoisson, 1000, std::numeric_limits<double>::infinity());
  m.strength = strength;
  return m;
}

// World positions of a uniform uniaxial stress `stress` (Pa, small strain) along the grid
// x axis: strain s / E along it, -nu s / E across.
void stretchUniaxially(TetMesh& mesh, const GridSpec& g, double stress) {
  const double along = stress / kYoungs, across = -kPoisson * stress / kYoungs;
  const Mat3 strain = g.rotation * Vec3(along, across, across).asDiagonal() * g.rotation.transpose();
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] = mesh.material[n] + strain * (mesh.material[n] - g.offset);
}

// A_n(d) = 1/2 sum_e V_e |beta_{e,n} . d| (rest configuration).
double directionalCrossSection(const TetMesh& mesh, int32_t node, const Vec3& d) {
  double sum = 0;
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k) {
    const int32_t ec = mesh.incidence[k];
    sum += mesh.volume[ec / 4] * std::abs(mesh.beta[ec / 4].row(ec % 4).dot(d));
  }
  return 0.5 * sum;
}

// Grid coordinates (i, j, k) of node n of a grid mesh built without jitter along the box.
bool onEndFace(const Vec3& gridPosition, const GridSpec& g) {
  return gridPosition.x() < 1e-9 || gridPosition.x() > g.nx * g.h - 1e-9;
}

GridSpec block(int cubes, double h, double jitter) {
  GridSpec g;
  g.nx = g.ny = g.nz = cubes;
  g.h = h;
  g.jitter = jitter;
  g.seed = 5;
  g.rotation = testing::arbitraryRotation();
  g.offset = Vec3(0.1, 0.2, -0.3);
  return g;
}

TEST(FractureThreshold, UniaxialStressGivesSeparationOfStressTimesCrossSection) {
  // The premise: at every node off the two loaded end faces (interior, and on the free
  // sides, whose normals are across the load) eq. 32 gives v+ = s A_n(d) along the load d.
  const GridSpec g = block(4, 0.05, 0.2);
  const Material m = strengthMaterial(1e9);
  std::vector<Vec3> grid;
  TetMesh mesh = testing::buildGridMesh(g, m, &grid);
  const double s = 1e3;  // Pa: strain 1e-4
  stretchUniaxially(mesh, g, s);
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, m, scratch, zeta);
  const Vec3 d = g.rotation * Vec3::UnitX();
  int tested = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    if (onEndFace(grid[n], g)) continue;
    const PrincipalValue p = largestEigenpair(zeta[n]);
    const double expected = s * directionalCrossSection(mesh, static_cast<int32_t>(n), d);
    // Relative 5e-4: the forces act on the deformed body (F = I + O(1e-4)).
    EXPECT_NEAR(p.value, expected, 5e-4 * expected) << "node " << n;
    EXPECT_GT(std::abs(p.direction.dot(d)), 1 - 1e-6) << "node " << n;
    ++tested;
  }
  EXPECT_EQ(tested, 5 * 5 * 3);
}

TEST(FractureThreshold, CrossSectionIsTheDirectionalOneAveragedOverDirections) {
  const GridSpec g = block(3, 0.05, 0.2);
  const Material m = strengthMaterial(1);
  const TetMesh mesh = testing::buildGridMesh(g, m);
  // Fibonacci sphere: 20000 nearly uniform directions; the mean of |cos| has a kink, so
  // the quadrature error is of order 1e-4 (tolerance 1e-3).
  const int count = 20000;
  for (int32_t node : {0, 21, 42, 63}) {
    double mean = 0;
    for (int i = 0; i < count; ++i) {
      const double z = 1 - (2 * i + 1.0) / count, r = std::sqrt(1 - z * z);
      const double phi = i * std::numbers::pi * (3 - std::sqrt(5.0));
      mean += directionalCrossSection(mesh, node, Vec3(r * std::cos(phi), r * std::sin(phi), z));
    }
    mean /= count;
    EXPECT_NEAR(nodeCrossSection(mesh, node), mean, 1e-3 * mean) << "node " << node;
  }
}

// Sorted thresholds of the block's interior nodes for each material (a surface node has
// about half an interior node's cross-section, and a finer block has a smaller share of
// them). One mesh for all: the thresholds depend on its geometry and the material only.
std::vector<std::vector<double>> interiorThresholds(const GridSpec& g, const std::vector<Material>& materials) {
  std::vector<Vec3> grid;
  const TetMesh mesh = testing::buildGridMesh(g, materials.front(), &grid);
  std::vector<std::vector<double>> t(materials.size());
  const double size = g.nx * g.h;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    if ((grid[n].array() < 1e-9).any() || (grid[n].array() > size - 1e-9).any()) continue;
    for (std::size_t k = 0; k < materials.size(); ++k)
      t[k].push_back(nodeThreshold(mesh, materials[k], static_cast<int32_t>(n)));
  }
  for (auto& v : t) std::sort(v.begin(), v.end());
  return t;
}

double median(const std::vector<double>& sorted) { return sorted[sorted.size() / 2]; }

TEST(FractureThreshold, ThresholdsScaleWithTheMeshAsTheModelSays) {
  // The same 0.2 m block at h and h / 2. Strength: tau_n ~ A_n ~ h^2, factor 1/4.
  // Fracture energy: tau_n ~ A_n^(3/2) / V_n^(1/2) ~ h^(3/2), factor 2^(-3/2). The
  // paper's toughness: factor 1 (the same force on any mesh).
  Material strength = strengthMaterial(2e5);
  Material energy = strengthMaterial(std::numeric_limits<double>::infinity());
  energy.fractureEnergy = 50;
  const Material paper = testing::testMaterial(kYoungs, kPoisson, 1000, 33.1);
  const double h = 0.05;
  // Without jitter the two meshes are similar figures: every node type's threshold
  // scales exactly (to rounding, 1e-12).
  for (double jitter : {0.0, 0.2}) {
    const GridSpec coarse = block(6, h, jitter), fine = block(12, h / 2, jitter);
    // With jitter 0.2 the stars are random draws from one distribution scaled by h: the
    // medians over 125 and 1331 interior nodes agree to sampling error, measured 0.8% and 0.6% off
    // (strength, energy);
    // tolerance 3%.
    const double tol = jitter == 0 ? 1e-12 : 0.03;
    const auto c = interiorThresholds(coarse, {strength, energy, paper});
    const auto f = interiorThresholds(fine, {strength, energy, paper});
    const auto &sc = c[0], &sf = f[0], &ec = c[1], &ef = f[1], &pc = c[2], &pf = f[2];
    EXPECT_NEAR(median(sf) / median(sc), 0.25, 0.25 * tol) << "jitter " << jitter;
    EXPECT_NEAR(median(ef) / median(ec), std::pow(2.0, -1.5), std::pow(2.0, -1.5) * tol) << "jitter " << jitter;
    if (jitter == 0) {
      EXPECT_NEAR(sf.front() / sc.front(), 0.25, 0.25 * tol);
      EXPECT_NEAR(sf.back() / sc.back(), 0.25, 0.25 * tol);
    }
    EXPECT_EQ(pc.front(), 33.1);
    EXPECT_EQ(pf.back(), 33.1);
  }
}

TEST(FractureThreshold, GriffithNodeThresholdFromAreaAndVolume) {
  // tau_n = sqrt(E G_c / (pi a)) A with a = V / A: the law, at one made-up node.
  Material m = strengthMaterial(std::numeric_limits<double>::infinity());
  m.fractureEnergy = 40;
  const double area = 2e-4, volume = 3e-6, a = volume / area;
  const double expected = std::sqrt(m.youngsModulus() * 40 / (std::numbers::pi * a)) * area;
  EXPECT_NEAR(nodeThreshold(m, area, volume), expected, 1e-12 * expected);  // rounding
  EXPECT_EQ(nodeThreshold(m, 0, 0), std::numeric_limits<double>::infinity());  // a node with no elements
}

// A bar along the grid x axis, 0.48 x 0.12 x 0.12 m, at element size h.
GridSpec bar(double h) {
  GridSpec g;
  g.h = h;
  g.nx = static_cast<int>(std::lround(0.48 / h));
  g.ny = g.nz = static_cast<int>(std::lround(0.12 / h));
  g.jitter = 0.2;
  g.seed = 17;
  g.rotation = testing::arbitraryRotation();
  g.offset = Vec3(0.2, -0.1, 0.5);
  return g;
}

// The uniform uniaxial stress at which the first node of the bar reaches its threshold:
// v+ is linear in s at small strain, so s* = s0 min_n tau_n / v+_n(s0).
double criticalStress(const GridSpec& g, const Material& m) {
  TetMesh mesh = testing::buildGridMesh(g, m);
  const double s0 = 1e3;
  stretchUniaxially(mesh, g, s0);
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, m, scratch, zeta);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    const double v = largestEigenpair(zeta[n]).value;
    if (v > 0) best = std::min(best, nodeThreshold(mesh, m, static_cast<int32_t>(n)) / v);
  }
  return s0 * best;
}

// Node splits fractureBody makes on the bar held at a uniform stress s.
long long splitsAtStress(const GridSpec& g, const Material& m, double s) {
  Body body;
  body.material = m;
  body.mesh = testing::buildGridMesh(g, m);
  stretchUniaxially(body.mesh, g, s);
  FractureScratch scratch;
  FractureStatistics stats;
  std::vector<FractureEvent> events;
  fractureBody(body, 0, 0, FractureSettings{}, scratch, stats, events);
  return stats.nodesSplit;
}

TEST(FractureThreshold, BarUnderUniformTensionBreaksAtTheStrengthGivenAtTwoMeshSizes) {
  const double sigma = 2e4;  // Pa
  const Material m = strengthMaterial(sigma);
  const double coarse = criticalStress(bar(0.04), m), fine = criticalStress(bar(0.02), m);
  // The threshold uses the direction mean of a node's cross-section; along the load a
  // node's cross-section differs from that mean by its star's anisotropy, and the first
  // node to fail is the one whose star is widest across the load. Measured on these
  // jittered grids: s* / sigma_c = 0.904 (h 0.04) and 0.846 (h 0.02); tolerance 25% of
  // sigma_c, and 10% between the two mesh sizes (the same distribution of star shapes,
  // but 8x more nodes to draw the widest from: 6.4% apart).
  EXPECT_NEAR(coarse / sigma, 1, 0.25);
  EXPECT_NEAR(fine / sigma, 1, 0.25);
  EXPECT_NEAR(fine / coarse, 1, 0.10);
  // The running fracture stage agrees: nothing below s*, a split just above it.
  for (double h : {0.04, 0.02}) {
    const double critical = h == 0.04 ? coarse : fine;
    EXPECT_EQ(splitsAtStress(bar(h), m, 0.98 * critical), 0) << "h " << h;
    EXPECT_GE(splitsAtStress(bar(h), m, 1.02 * critical), 1) << "h " << h;
  }
  // The paper's toughness on the same bars: the strength it means grows about 4x with
  // h / 2 (A_n ~ h^2; measured 3.57x, the widest star again a little wider on the finer bar).
  const Material paper = testing::testMaterial(kYoungs, kPoisson, 1000, 1.0);
  EXPECT_NEAR(criticalStress(bar(0.02), paper) / criticalStress(bar(0.04), paper), 4, 0.6);  // 15%: as above, widest-star draws
}

TEST(FractureThreshold, CachedThresholdsMatchAFreshComputationAfterRemeshing) {
  // Pulled well past its strength, the bar splits many nodes in one call, each split
  // changing its neighbours' elements, then separates pinched nodes. Every cached tau_n
  // must equal the one computed from the final mesh, bit for bit.
  const GridSpec g = bar(0.04);
  const Material m = strengthMaterial(2e4);
  Body body;
  body.material = m;
  body.mesh = testing::buildGridMesh(g, m);
  stretchUniaxially(body.mesh, g, 3 * 2e4);
  FractureScratch scratch;
  FractureStatistics stats;
  std::vector<FractureEvent> events;
  ASSERT_TRUE(fractureBody(body, 0, 0, FractureSettings{}, scratch, stats, events));
  EXPECT_GE(stats.nodesSplit, 5);
  for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n)
    EXPECT_EQ(scratch.thresholds[n], nodeThreshold(body.mesh, m, static_cast<int32_t>(n))) << "node " << n;
}

}  // namespace
}  // namespace fracture::sim
