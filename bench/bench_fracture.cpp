// Fracture kernels: the per-step check (stress decomposition, tensile forces, separation
// tensors, failure test) in element-steps per second (items_per_second) at 1 and 2
// threads, and the cost of one node split with local remeshing.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <random>

#include "collide/contact_bounds.hpp"
#include "sim/fracture.hpp"
#include "sim/internal_force.hpp"
#include "sim/remesh.hpp"
#include "sim/separation_tensor.hpp"
#include "sim/time_step.hpp"
#include "../tests/sim/test_fracture_meshes.hpp"

namespace {

using namespace fracture::sim;

// 15^3 cubes x 6 = 20250 elements, 4096 nodes, strained about 1% with a random field
// (stretch 1.01), or pressed (stretch 0.97: a body squeezed by 3%, tension only from the
// random field, as where a dropped bowl meets the floor).
Body makeBody(double toughness, double stretch = 1.01) {
  testing::GridSpec g;
  g.nx = g.ny = g.nz = 15;
  g.h = 0.02;
  g.jitter = 0.2;
  g.rotation = testing::arbitraryRotation();
  Body b;
  b.material = testing::testMaterial(1e7, 0.25, 1000, toughness, 1e-4);
  b.mesh = testing::buildGridMesh(g, b.material);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    b.mesh.world[n] = stretch * b.mesh.world[n] + 1e-4 * Vec3(u(rng), u(rng), u(rng));
    b.mesh.velocity[n] = 0.01 * Vec3(u(rng), u(rng), u(rng));
  }
  return b;
}

// fractureBody() at 1 and 2 threads. toughness_scale 0: so tough that the cheap bound
// clears every node (a quiet body: the screen alone). Otherwise toughness is that
// multiple of the mesh's largest v+, so nodes pass the screen but none splits.
void fractureCheck(benchmark::State& state, double toughnessScale, double stretch = 1.01) {
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, state.range(0));
  Body body = makeBody(1e30, stretch);
  if (toughnessScale > 0) {
    SeparationScratch s;
    std::vector<Mat3> zeta;
    separationTensors(body.mesh, body.material, s, zeta);
    double peak = 0;
    for (const Mat3& z : zeta) peak = std::max(peak, largestEigenpair(z).value);
    body.material.toughness = toughnessScale * peak;
  }
  FractureScratch scratch;
  FractureStatistics stats;
  std::vector<FractureEvent> events;
  for (auto _ : state) {
    const bool changed = fractureBody(body, 0, 0.0, FractureSettings{}, scratch, stats, events);
    benchmark::DoNotOptimize(changed);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(body.mesh.elementCount()));
  state.counters["decomposed_fraction"] = double(stats.elementsChecked) / double(stats.elementsScreened);
  state.counters["splits"] = double(stats.nodesSplit);
}
void BM_FractureCheckQuiet(benchmark::State& state) { fractureCheck(state, 0); }
void BM_FractureCheckLoaded(benchmark::State& state) { fractureCheck(state, 1.01); }
// Pressed, toughness 1.01x its largest v+: the total-force bounds clear what the random
// field's tension cannot reach (separation_bound.hpp).
void BM_FractureCheckPressed(benchmark::State& state) { fractureCheck(state, 1.01, 0.97); }
BENCHMARK(BM_FractureCheckQuiet)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FractureCheckLoaded)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FractureCheckPressed)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// The force pass on the same body, so one run gives the fracture check's cost in force
// passes (issue 21's target: at most one).
void BM_ForcePassSameBody(benchmark::State& state) {
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, state.range(0));
  Body body = makeBody(1e30);
  std::vector<Vec3> force(body.mesh.nodeCount());
  for (auto _ : state) {
    std::fill(force.begin(), force.end(), Vec3::Zero());
    benchmark::DoNotOptimize(addInternalForces(body.mesh, body.materials(), body.scratch, force));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(body.mesh.elementCount()));
}
BENCHMARK(BM_ForcePassSameBody)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// A step's force pass and fracture check together, as World::stepBy runs them: the
// check evaluates the next force pass with its screen (internal_force.hpp ForcesAhead),
// so the pass itself only gathers. Minus BM_ForcePassSameBody, over it: what the
// fracture test adds to a step, in force passes (issue 21's target: at most one).
void forcesAndCheck(benchmark::State& state, double toughnessScale, double stretch = 1.01) {
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, state.range(0));
  Body body = makeBody(1e30, stretch);
  if (toughnessScale > 0) {
    SeparationScratch s;
    std::vector<Mat3> zeta;
    separationTensors(body.mesh, body.material, s, zeta);
    double peak = 0;
    for (const Mat3& z : zeta) peak = std::max(peak, largestEigenpair(z).value);
    body.material.toughness = toughnessScale * peak;
  }
  FractureScratch scratch;
  FractureStatistics stats;
  std::vector<FractureEvent> events;
  std::vector<Vec3> force(body.mesh.nodeCount());
  for (auto _ : state) {
    std::fill(force.begin(), force.end(), Vec3::Zero());
    benchmark::DoNotOptimize(addInternalForces(body.mesh, body.materials(), body.scratch, force));
    benchmark::DoNotOptimize(fractureBody(body, 0, 0.0, FractureSettings{}, scratch, stats, events));
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(body.mesh.elementCount()));
  state.counters["passes_reused"] = double(body.scratch.passesReused) / double(state.iterations());
  state.counters["decomposed_fraction"] = double(stats.elementsChecked) / double(stats.elementsScreened);
}
void BM_ForcesAndCheckQuiet(benchmark::State& state) { forcesAndCheck(state, 0); }
void BM_ForcesAndCheckLoaded(benchmark::State& state) { forcesAndCheck(state, 1.01); }
void BM_ForcesAndCheckPressed(benchmark::State& state) { forcesAndCheck(state, 1.01, 0.97); }
BENCHMARK(BM_ForcesAndCheckQuiet)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ForcesAndCheckLoaded)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ForcesAndCheckPressed)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// The unscreened pass: decomposition, tensile forces and zeta for every element and node.
void BM_SeparationTensors(benchmark::State& state) {
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, state.range(0));
  Body body = makeBody(1e30);
  SeparationScratch scratch;
  std::vector<Mat3> zeta;
  for (auto _ : state) {
    separationTensors(body.mesh, body.material, scratch, zeta);
    benchmark::DoNotOptimize(zeta.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(body.mesh.elementCount()));
}
BENCHMARK(BM_SeparationTensors)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->UseRealTime();

// One split of an interior node along a random plane, on the 20k-element mesh (the
// incidence rebuild, O(#E), is part of it); the mesh is restored between iterations.
void BM_NodeSplit(benchmark::State& state) {
  const Body original = makeBody(1.0);
  Body body = original;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1);
  const int32_t node = static_cast<int32_t>(original.mesh.nodeCount() / 2 + 8);  // near the middle
  int64_t splits = 0, elementsAdded = 0;
  for (auto _ : state) {
    state.PauseTiming();
    body.mesh = original.mesh;
    // Spare capacity, as a running mesh has (vector growth is amortized there; an exact
    // copy would reallocate and copy every array on the first push_back).
    TetMesh& m = body.mesh;
    const std::size_t ne = m.elementCount() + 64, nn = m.nodeCount() + 64;
    m.elements.reserve(ne), m.beta.reserve(ne), m.volume.reserve(ne), m.omegaSqBound.reserve(ne);
    m.originalFaces.reserve(ne), m.material.reserve(nn), m.world.reserve(nn), m.velocity.reserve(nn);
    m.mass.reserve(nn), m.fixed.reserve(nn);
    const Vec3 normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    state.ResumeTiming();
    const NodeSplit s = splitNode(body.mesh, body.material, node, normal);
    benchmark::DoNotOptimize(s.split);
    splits += s.split;
    elementsAdded += static_cast<int64_t>(body.mesh.elementCount() - original.mesh.elementCount());
  }
  state.counters["split_fraction"] = double(splits) / double(state.iterations());
  state.counters["elements_added"] = double(elementsAdded) / double(state.iterations());
}
BENCHMARK(BM_NodeSplit)->Unit(benchmark::kMicrosecond);

// The O(#E) part of a split: the incidence rebuild alone, for comparison.
void BM_BuildIncidence(benchmark::State& state) {
  Body body = makeBody(1.0);
  for (auto _ : state) {
    body.mesh.buildIncidence();
    benchmark::DoNotOptimize(body.mesh.incidence.data());
  }
}
BENCHMARK(BM_BuildIncidence)->Unit(benchmark::kMicrosecond);

// The parts of a split that do not scale with the patch: each bisected element's exact
// frequency bound (a 12x12 eigen-solve), the step search a mesh change triggers, and the
// force kernel's block layout.
void BM_ElementFrequencyBound(benchmark::State& state) {
  const Body body = makeBody(1.0);
  std::size_t e = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(elementOmegaSqBound(body.mesh.beta[e], body.mesh.volume[e], body.material));
    e = (e + 1) % body.mesh.elementCount();
  }
}
BENCHMARK(BM_ElementFrequencyBound)->Unit(benchmark::kMicrosecond);

void BM_SystemStableStep(benchmark::State& state) {
  const Body body = makeBody(1.0);
  const double omega = std::sqrt(*std::max_element(body.mesh.omegaSqBound.begin(), body.mesh.omegaSqBound.end()));
  // Arg 1: a new omega every call (the search); 0: the same one (a remembered answer).
  const bool fresh = state.range(0) != 0;
  double w = omega;
  for (auto _ : state) {
    if (fresh) w *= 1 + 1e-12;
    benchmark::DoNotOptimize(systemStableStep(Integrator::SymplecticEuler, w, body.material.dampingTime()));
  }
}
BENCHMARK(BM_SystemStableStep)->Arg(0)->Arg(1)->ArgName("new_omega")->Unit(benchmark::kMicrosecond);

void BM_ElementBlocksBuild(benchmark::State& state) {
  const Body body = makeBody(1.0);
  ElementBlocks blocks;
  for (auto _ : state) {
    blocks.build(body.mesh);
    benchmark::DoNotOptimize(blocks.grad.data());
  }
}
BENCHMARK(BM_ElementBlocksBuild)->Unit(benchmark::kMicrosecond);

// What each contact force's step bound costs after a remesh (ground and body contact
// each call it): per-node sums of element section areas over the lumped masses.
void BM_MaxSectionPerNodeMass(benchmark::State& state) {
  const Body body = makeBody(1.0);
  for (auto _ : state) benchmark::DoNotOptimize(fracture::collide::maxSectionPerNodeMass(body.mesh));
}
BENCHMARK(BM_MaxSectionPerNodeMass)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
