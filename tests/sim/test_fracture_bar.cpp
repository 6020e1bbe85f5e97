// The fracture stage in a running World: bars and a notched plate pulled or pushed at
// their ends (ALGORITHM.md sec. 5), on irregular meshes in arbitrary orientations.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "sim/fracture.hpp"
#include "sim/fragments.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/world.hpp"
#include "test_fracture_meshes.hpp"

namespace fracture::sim {
namespace {

using testing::GridSpec;

constexpr double kPi = 3.14159265358979323846;

// A bar along the grid x axis, placed by `g.rotation`, with both end faces clamped; the
// far end is driven along the axis at `speed` (m/s; negative pushes).
struct PulledBar {
  GridSpec grid;
  Material material;
  World world;
  FractureStage* stage = nullptr;
  Vec3 axis;
  double length;
  double speed;
  MeshReference reference;

  PulledBar(const GridSpec& g, const Material& m, double speed_, const FractureSettings& settings = {})
      : grid(g), material(m), speed(speed_) {
    axis = g.rotation * Vec3::UnitX();
    length = g.nx * g.h;
    Body body;
    body.name = "bar";
    body.material = m;
    body.mesh = testing::buildGridMesh(g, m);
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) {
      const double s = alongAxis(body.mesh.material[n]);
      if (s < 1e-9 || s > length - 1e-9) body.mesh.fixed[n] = 1;
    }
    reference = referenceOf(body.mesh, m.density);
    world.bodies.push_back(std::move(body));
    world.gravity = Vec3::Zero();
    auto s = std::make_unique<FractureStage>(settings);
    stage = s.get();
    world.postStepStages.push_back(std::move(s));
    world.monitor.runawayFactor = 1e30;  // the driven end pumps energy in on purpose
    world.initialize();
  }

  double alongAxis(const Vec3& materialPosition) const { return axis.dot(materialPosition - grid.offset); }

  // Moves the driven end (every fixed node at the far end, duplicates included), then steps.
  void step() {
    TetMesh& mesh = world.bodies[0].mesh;
    const double h = world.timeStep();
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      if (mesh.fixed[n] && alongAxis(mesh.material[n]) > length / 2) {
        mesh.world[n] += h * speed * axis;
        mesh.velocity[n] = speed * axis;
      }
    world.step();
  }

  double strain() const { return speed * world.time / length; }
};

// Largest separation eigenvalue over the nodes of the bar stretched statically and
// uniformly along its axis by `strain`: the scale toughness is set against.
double uniformStretchSeparation(const GridSpec& g, const Material& m, double strain) {
  TetMesh mesh = testing::buildGridMesh(g, m);
  const Vec3 axis = g.rotation * Vec3::UnitX();
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    mesh.world[n] += strain * axis * axis.dot(mesh.material[n] - g.offset);
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  separationTensors(mesh, m, scratch, zeta);
  double best = 0;
  for (const Mat3& z : zeta) best = std::max(best, largestEigenpair(z).value);
  return best;
}

GridSpec irregularBar() {
  GridSpec g;
  g.nx = std::getenv("NX") ? std::atoi(std::getenv("NX")) : 12; g.ny = g.nz = std::getenv("NY") ? std::atoi(std::getenv("NY")) : 3;
  g.h = 0.04;  // a 0.48 m x 0.12 m x 0.12 m bar of 648 elements
  g.jitter = 0.2;
  g.seed = 17;
  g.rotation = testing::arbitraryRotation();
  g.offset = Vec3(0.2, -0.1, 0.5);
  return g;
}

Material barMaterial(double toughness) { return testing::testMaterial(1e7, 0.25, 1000, toughness, 2e-5); }

double angleToAxisDegrees(const Vec3& normal, const Vec3& axis) {
  return std::acos(std::min(1.0, std::abs(normal.normalized().dot(axis)))) * 180 / kPi;
}

// A free bar set in motion with the velocity field v = rate (s - L/2) axis (its halves
// flying apart). Tension builds everywhere until unloading waves from the free ends meet
// in the middle, so the middle is loaded the most.
struct FlyingApartBar {
  World world;
  FractureStage* stage = nullptr;
  Vec3 axis;
  double length;
  MeshReference reference;
  GridSpec grid;

  FlyingApartBar(const GridSpec& g, const Material& m, double rate, const FractureSettings& settings) : grid(g) {
    axis = g.rotation * Vec3::UnitX();
    length = g.nx * g.h;
    Body body;
    body.name = "bar";
    body.material = m;
    body.mesh = testing::buildGridMesh(g, m);
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n)
      body.mesh.velocity[n] = rate * (alongAxis(body.mesh.material[n]) - length / 2) * axis;
    reference = referenceOf(body.mesh, m.density);
    world.bodies.push_back(std::move(body));
    world.gravity = Vec3::Zero();
    auto s = std::make_unique<FractureStage>(settings);
    stage = s.get();
    world.postStepStages.push_back(std::move(s));
    world.initialize();
  }
  double alongAxis(const Vec3& materialPosition) const { return axis.dot(materialPosition - grid.offset); }
};

TEST(FractureStage, BarPulledApartCracksAcrossItsAxis) {
  const GridSpec g = irregularBar();
  // Toughness: what a uniform 1% stretch would produce, so the bar breaks at about 1%.
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  FractureSettings settings;
  settings.remesh.minVolumeFraction = std::getenv("MVF") ? std::atof(std::getenv("MVF")) : 0.01;
  const double rate = std::getenv("RATE") ? std::atof(std::getenv("RATE")) : 6.0;
  FlyingApartBar bar(g, barMaterial(tau), rate, settings);
  std::size_t pieces = 1;
  std::cout << "dt0 " << bar.world.timeStep() << "\n";
  while (bar.world.time < (std::getenv("TEND") ? std::atof(std::getenv("TEND")) : 0.01) && pieces < 2) {
    bar.world.step();
    if (bar.world.steps % 10 == 0) pieces = fragments(bar.world.bodies[0].mesh).size();
  }
  const FractureFrame frame = bar.stage->takeFrame();
  ASSERT_FALSE(frame.events.empty()) << "no fracture by t = " << bar.world.time;
  const FractureEvent& first = frame.events.front();
  // The first crack opens across the axis: 10 degrees allows for the irregular mesh.
  EXPECT_LE(angleToAxisDegrees(first.normal, bar.axis), 10.0);
  int across = 0;
  for (const FractureEvent& e : frame.events) { across += angleToAxisDegrees(e.normal, bar.axis) <= 10.0;
    const auto& mm = bar.world.bodies[0].mesh;
    std::cout << "  ev t " << e.time << " node " << e.node << " s " << bar.alongAxis(mm.material[e.node]) << " ang " << angleToAxisDegrees(e.normal, bar.axis) << " ratio " << e.separation / tau << " bis " << e.bisections << " added " << e.elementsAdded << "\n"; }
  std::cout << "events " << frame.events.size() << " across " << across << " pieces " << pieces << " t " << bar.world.time << " dt " << bar.world.timeStep() << " steps " << bar.world.steps << "\n";
  EXPECT_GE(pieces, 2u) << "the bar did not separate by t = " << bar.world.time;
  const std::vector<std::string> bad = checkMeshInvariants(bar.world.bodies[0].mesh, bar.reference);
  EXPECT_TRUE(bad.empty()) << bad.front();
}

TEST(FractureStage, BarUnderCompressionDoesNotBreak) {
  const GridSpec g = irregularBar();
  const double tau = uniformStretchSeparation(g, barMaterial(1), 0.01);
  PulledBar bar(g, barMaterial(tau), -0.2);
  while (bar.world.time < 0.05) bar.step();  // 2% compression: twice the breaking stretch
  const FractureStatistics& s = bar.stage->total();
  std::cout << "peak " << s.peakSeparationRatio << " checked " << s.elementsChecked << "\n";
  EXPECT_EQ(s.nodesSplit, 0);
  EXPECT_EQ(s.nodesFailed, 0);
  EXPECT_LT(s.peakSeparationRatio, 0.5);
}

}  // namespace
}  // namespace fracture::sim
