// Internal-force pass (elastic + viscous + per-node gather) in element-steps per
// second on a ~20k-element mesh (the targets' size) and a ~160k-element one, at 1 and 2
// threads: the larger mesh shows what the second thread gains once each pass's fixed
// costs (starting and joining its parallel regions, its serial parts) are small beside
// its work.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <random>

#include "sim/fracture.hpp"
#include "sim/internal_force.hpp"
#include "sim/separation_tensor.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;

template <bool Reference>
static void BM_InternalForces(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.phi = 1;
  mat.psi = 1;
  // n x n x n cubes x 6: 20,250 elements at n = 15, 162,000 at n = 30.
  const int n = static_cast<int>(state.range(1));
  sim::TetMesh mesh = test::boxMesh(n, n, n, sim::Vec3(0.3, 0.3, 0.3), mat);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (auto& x : mesh.world) x += sim::Vec3(u(rng), u(rng), u(rng));
  sim::ForceScratch scratch;
  std::vector<sim::Vec3> force(mesh.nodeCount());
  for (auto _ : state) {
    std::fill(force.begin(), force.end(), sim::Vec3::Zero());
    if constexpr (Reference)
      benchmark::DoNotOptimize(sim::addInternalForcesReference(mesh, mat, scratch, force));
    else
      benchmark::DoNotOptimize(sim::addInternalForces(mesh, mat, scratch, force));
  }
  state.counters["element_steps_per_s"] =
      benchmark::Counter(double(mesh.elementCount()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["elements"] = double(mesh.elementCount());
  // The parallelism the passes ran with: shows the thread limit took effect.
  state.counters["threads"] = double(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}
// Blocked (the real pass) and the scalar per-element reference, side by side.
BENCHMARK(BM_InternalForces<false>)
    ->Name("InternalForces/blocked")
    ->ArgsProduct({{1, 2}, {15, 30}})
    ->ArgNames({"threads", "cubes"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InternalForces<true>)
    ->Name("InternalForces/reference")
    ->ArgsProduct({{1, 2}, {15}})
    ->ArgNames({"threads", "cubes"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

// One step's force pass followed by the fracture check (screen, decomposition where the
// screen cannot clear a node, separation tensors, failure test), as World::stepBy runs
// them, in element-steps per second of the pair. The mesh is stretched 1% along x.
// `loaded` 0: toughness 100x the largest v+ (a quiet body: the screen clears nearly every
// node); 1: toughness 1.01x the largest v+ (every node near failure, none fails: the
// worst case without a split).
static void BM_ForcesWithFractureCheck(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  sim::Body body;
  body.material = test::testMaterial(1e6, 0.3, 1000);
  body.material.phi = 1;
  body.material.psi = 1;
  body.mesh = test::boxMesh(15, 15, 15, sim::Vec3(0.3, 0.3, 0.3), body.material);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (auto& x : body.mesh.world) x = sim::Vec3(1.01 * x.x(), x.y(), x.z()) + sim::Vec3(u(rng), u(rng), u(rng));
  {
    sim::SeparationScratch s;
    std::vector<sim::Mat3> zeta;
    sim::separationTensors(body.mesh, body.material, s, zeta);
    double peak = 0;
    for (const sim::Mat3& z : zeta) peak = std::max(peak, sim::largestEigenpair(z).value);
    body.material.toughness = (state.range(1) ? 1.01 : 100.0) * peak;
  }
  sim::FractureScratch scratch;
  sim::FractureStatistics stats;
  std::vector<sim::FractureEvent> events;
  std::vector<sim::Vec3> force(body.mesh.nodeCount());
  for (auto _ : state) {
    std::fill(force.begin(), force.end(), sim::Vec3::Zero());
    benchmark::DoNotOptimize(sim::addInternalForces(body.mesh, body.material, body.scratch, force));
    benchmark::DoNotOptimize(sim::fractureBody(body, 0, 0.0, sim::FractureSettings{}, scratch, stats, events));
  }
  state.counters["element_steps_per_s"] =
      benchmark::Counter(double(body.mesh.elementCount()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["decomposed_fraction"] = double(stats.elementsChecked) / double(stats.elementsScreened);
  state.counters["splits"] = double(stats.nodesSplit);
  state.counters["threads"] = double(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
}
BENCHMARK(BM_ForcesWithFractureCheck)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "loaded"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
