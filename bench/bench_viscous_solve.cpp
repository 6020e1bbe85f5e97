// The imex integrator's viscous solve (sim/implicit_viscosity.hpp): one application of
// the damping operator D (the cached-F operator the solve runs, and the full force
// kernel with the elastic moduli zeroed that it replaced), and one whole solve, on a
// deformed clay box the size of bowl_3 (~1,900 elements) and of ~20k elements.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>
#include <random>

#include "sim/damping_operator.hpp"
#include "sim/implicit_viscosity.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;

namespace {

sim::Material clay() {  // Table 1's bowls
  sim::Material m;
  m.lambda = 2.65e6, m.mu = 3.97e6, m.phi = 264, m.psi = 397, m.density = 1013;
  return m;
}

// n x n x n cubes x 6 elements (n 7: 2,058; n 15: 20,250), 1 cm cubes, 1% perturbed.
sim::TetMesh box(int n) {
  sim::TetMesh mesh = test::boxMesh(n, n, n, sim::Vec3(0.01 * n, 0.01 * n, 0.01 * n), clay());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-4, 1e-4);
  for (auto& x : mesh.world) x += sim::Vec3(u(rng), u(rng), u(rng));
  return mesh;
}

std::vector<sim::Vec3> field(std::size_t n, double scale) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<sim::Vec3> v(n);
  for (auto& x : v) x = sim::Vec3(u(rng), u(rng), u(rng));
  return v;
}

void counters(benchmark::State& state, const sim::TetMesh& mesh) {
  state.counters["elements"] = double(mesh.elementCount());
  state.counters["element_applies_per_s"] =
      benchmark::Counter(double(mesh.elementCount()) * state.iterations(), benchmark::Counter::kIsRate);
}

}  // namespace

// Args: mesh n, threads.
static void BM_DampingForceKernel(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(1));
  const sim::TetMesh mesh = box(int(state.range(0)));
  const sim::Material m = clay();
  const auto v = field(mesh.nodeCount(), 0.1);
  sim::ForceScratch scratch;
  std::vector<sim::Vec3> f(mesh.nodeCount());
  for (auto _ : state) {
    std::fill(f.begin(), f.end(), sim::Vec3::Zero());
    sim::addViscousForces(mesh, m, v, scratch, f);
    benchmark::DoNotOptimize(f.data());
  }
  counters(state, mesh);
}
BENCHMARK(BM_DampingForceKernel)->Name("DampingApply/force_kernel")->Args({7, 1})->Args({15, 1})->Args({15, 2})
    ->UseRealTime()->Unit(benchmark::kMicrosecond);

static void BM_DampingOperator(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(1));
  const sim::TetMesh mesh = box(int(state.range(0)));
  const sim::Material m = clay();
  const auto v = field(mesh.nodeCount(), 0.1);
  sim::ElementBlocks blocks;
  blocks.build(mesh);
  sim::DampingOperator d;
  std::vector<double> cornerBlock(mesh.elementCount() * 24);
  d.prepare(mesh, m, blocks, cornerBlock.data());
  std::vector<sim::Vec3> corner(mesh.elementCount() * 4), f(mesh.nodeCount());
  for (auto _ : state) {
    // The operator and the incidence-order gather, as addViscousForces does both.
    d.apply(blocks, v.data(), corner.data());
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
      sim::Vec3 s = sim::Vec3::Zero();
      for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) s += corner[mesh.incidence[k]];
      f[n] = s;
    }
    benchmark::DoNotOptimize(f.data());
  }
  counters(state, mesh);
}
BENCHMARK(BM_DampingOperator)->Name("DampingApply/cached_F")->Args({7, 1})->Args({15, 1})->Args({15, 2})
    ->UseRealTime()->Unit(benchmark::kMicrosecond);

// One whole solve at the bowls' step (3e-6 s), right side a random force. Args: mesh n,
// threads, tolerance exponent k (tolerance 10^-k: 6, the solve's default, and 9, its
// value before 2026-12-23), start (0: from zero, the answers forgotten before every
// solve; 1: warm, each solve's right side the same force plus a fresh random part of
// 1e-3 of it, so the warm start's extrapolation is off by about that much, as a run's
// is: docs/integrators.md "Imex"). Until 2026-12-25 every solve had the same right
// side and kept its answers: the warm start then found the answer exactly and the
// bench timed no iteration at all.
static void BM_ViscousSolve(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(1));
  const sim::TetMesh mesh = box(int(state.range(0)));
  const sim::Material m = clay();
  const bool warm = state.range(3) != 0;
  const auto force = field(mesh.nodeCount(), 1e-3);
  std::vector<std::vector<sim::Vec3>> rhs(16, force);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1e-6, 1e-6);
  for (auto& hf : rhs)
    for (auto& x : hf) x += sim::Vec3(u(rng), u(rng), u(rng));
  sim::ForceScratch scratch;
  scratch.blocks.build(mesh);
  sim::ViscousSolveScratch ws;
  std::vector<sim::Vec3> dv;
  long long iterations = 0, solves = 0;
  for (auto _ : state) {
    if (!warm) ws.history.clear();
    const sim::ViscousSolve s = sim::solveViscousStep(mesh, m, 3e-6, rhs[std::size_t(solves) % rhs.size()], scratch,
                                                      ws, dv, std::pow(10.0, -double(state.range(2))));
    iterations += s.iterations;
    ++solves;
    benchmark::DoNotOptimize(dv.data());
  }
  counters(state, mesh);
  state.counters["cg_iterations"] = solves > 0 ? double(iterations) / double(solves) : 0.0;
}
BENCHMARK(BM_ViscousSolve)->Name("ViscousSolve")->ArgNames({"n", "threads", "tol_exp", "warm"})
    ->Args({7, 1, 6, 0})->Args({7, 1, 6, 1})->Args({7, 1, 9, 0})->Args({15, 1, 6, 0})->Args({15, 1, 6, 1})
    ->Args({15, 1, 9, 0})->Args({15, 2, 6, 0})->Args({15, 2, 6, 1})
    ->UseRealTime()->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
