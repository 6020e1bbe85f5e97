// Internal-force pass (elastic + viscous + per-node gather) in element-steps per
// second on a ~20k-element mesh, at 1 and 2 threads.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <random>

#include "sim/internal_force.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;

template <bool Reference>
static void BM_InternalForces(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.phi = 1;
  mat.psi = 1;
  // 15 x 15 x 15 cubes x 6 = 20,250 elements.
  sim::TetMesh mesh = test::boxMesh(15, 15, 15, sim::Vec3(0.3, 0.3, 0.3), mat);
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
}
// Blocked (the real pass) and the scalar per-element reference, side by side.
BENCHMARK(BM_InternalForces<false>)->Name("InternalForces/blocked")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InternalForces<true>)->Name("InternalForces/reference")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
