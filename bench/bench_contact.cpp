// Tet-tet contact cost (collide/tet_contact.hpp, broad_phase.hpp): two slabs of n x n x 2
// cubes (12 n^2 tets each) pressed into each other by 0.3 of a cube and offset by half a
// cube (non-conforming), every element near the interface: 10k elements (n = 20) and 50k
// (n = 46).
//  - BM_BroadPhase: one candidate-list rebuild on persistent FCL trees (box refit,
//    update, tree-vs-tree and self traversal, sort), after every node moved a little;
//    counters: candidate pairs, and pairs per second.
//  - BM_NarrowPhase: one addForces on the cached list (what every step costs between
//    rebuilds), under the potential law (the default) and the paper's (the law before
//    issue 14: the volume gradient costs more than a centroid); counters: candidate
//    pairs tested per second, contacts.
//  - BM_Step: addForces with the nodes moving 1/40 of the margin per step, so the list is
//    rebuilt every ~40 steps as in a run; per-step time including the amortized rebuild,
//    with and without gap certificates (collide/gap_certificate.hpp: pairs found apart
//    with room skip their test until their nodes have travelled it); counter
//    certified_share: the share of candidate tests the certificates skipped. Measured
//    2026-12-23 at load 8 (noisy, a few iterations): n = 20, 18.5 -> 16.0 ms a step, 59%
//    skipped; n = 46, 84.8 -> 71.5 ms, 55% skipped.
//    BM_NarrowPhase keeps the nodes still, so there the certificates skip every pair
//    apart after the first call (run with them off: the cost of the tests themselves).
#include <benchmark/benchmark.h>

#include "collide/boundary.hpp"
#include "collide/broad_phase.hpp"
#include "collide/tet_contact.hpp"
#include "support/box_mesh.hpp"

namespace {

using fracture::sim::Vec3;
namespace collide = fracture::collide;
namespace sim = fracture::sim;

std::vector<sim::Body> slabs(int n, bool breakable) {
  sim::Material mat = fracture::test::testMaterial(1e6, 0.3, 1000);
  if (breakable) mat.toughness = 1e9;  // self contact on, as for a body that can break
  const double cube = 0.01;
  std::vector<sim::Body> bodies(2);
  for (int b = 0; b < 2; ++b) {
    bodies[b].name = b ? "upper" : "lower";
    bodies[b].material = mat;
    const Vec3 origin = b ? Vec3(0.5 * cube, 0.5 * cube, 1.7 * cube) : Vec3::Zero();
    bodies[b].mesh = fracture::test::boxMesh(n, n, 2, Vec3(n * cube, n * cube, 2 * cube), mat, origin);
  }
  return bodies;
}

long long elementCount(const std::vector<sim::Body>& bodies) {
  return static_cast<long long>(bodies[0].mesh.elementCount() + bodies[1].mesh.elementCount());
}

void BM_BroadPhase(benchmark::State& state) {
  auto bodies = slabs(static_cast<int>(state.range(0)), state.range(1) != 0);
  collide::BroadPhaseInput input;
  for (const sim::Body& b : bodies) {
    input.elements.push_back(collide::meshBoundary(b.mesh).elements);
    input.selfContact.push_back(b.material.breakable());
  }
  collide::FclBroadPhase fcl;
  const double margin = 0.2 * 0.01 / 2;
  std::size_t pairs = fcl.findPairs(bodies, input, margin).size();
  double shift = 0;
  for (auto _ : state) {
    shift = shift > 0 ? -1e-5 : 1e-5;  // every box changes, as after a real step
    for (sim::Body& b : bodies)
      for (Vec3& x : b.mesh.world) x.x() += shift;
    pairs = fcl.findPairs(bodies, input, margin).size();
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["elements"] = static_cast<double>(elementCount(bodies));
  state.counters["pairs"] = static_cast<double>(pairs);
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(pairs), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_NarrowPhase(benchmark::State& state) {
  auto bodies = slabs(static_cast<int>(state.range(0)), state.range(1) != 0);
  collide::TetContactSettings settings;
  settings.law = state.range(2) ? collide::ContactLaw::Paper : collide::ContactLaw::Potential;
  settings.gapCertificates = false;  // still nodes: every test would be skipped
  collide::TetContact contact(settings);
  sim::NodeForces f(2);
  for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
  contact.addForces(bodies, 0, f);  // builds the list
  for (auto _ : state) {
    contact.addForces(bodies, 0, f);
    benchmark::DoNotOptimize(f[0][0]);
  }
  const auto& s = contact.statistics();
  state.counters["elements"] = static_cast<double>(elementCount(bodies));
  state.counters["pairs"] = static_cast<double>(s.candidatePairs);
  state.counters["contacts"] = static_cast<double>(s.lastContacts);
  state.counters["pairs_per_s"] =
      benchmark::Counter(static_cast<double>(s.candidatePairs), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Step(benchmark::State& state) {
  auto bodies = slabs(static_cast<int>(state.range(0)), false);
  collide::TetContactSettings settings;
  settings.gapCertificates = state.range(1) != 0;
  collide::TetContact contact(settings);
  sim::NodeForces f(2);
  for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
  contact.addForces(bodies, 0, f);
  const double step = contact.margin() / 40;
  for (auto _ : state) {
    for (Vec3& x : bodies[1].mesh.world) x.z() -= step * 1e-3;  // creeping in
    for (Vec3& x : bodies[0].mesh.world) x.x() += step;         // sliding: rebuild every ~40 steps
    contact.addForces(bodies, 0, f);
    benchmark::DoNotOptimize(f[0][0]);
  }
  const auto& s = contact.statistics();
  state.counters["elements"] = static_cast<double>(elementCount(bodies));
  state.counters["pairs"] = static_cast<double>(s.candidatePairs);
  state.counters["steps_per_rebuild"] = static_cast<double>(s.steps) / static_cast<double>(s.rebuilds);
  state.counters["broad_s_per_step"] = s.broadSeconds / static_cast<double>(s.steps);
  state.counters["narrow_s_per_step"] = s.narrowSeconds / static_cast<double>(s.steps);
  state.counters["certified_share"] = static_cast<double>(s.certifiedApart) / static_cast<double>(s.pairTests);
}

}  // namespace

// Args: {n, self contact}
BENCHMARK(BM_BroadPhase)->Args({20, 0})->Args({46, 0})->Args({20, 1})->Args({46, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
// BM_NarrowPhase: {n, self contact, law (0 potential, 1 paper)}
BENCHMARK(BM_NarrowPhase)->Args({20, 0, 0})->Args({46, 0, 0})->Args({20, 1, 0})->Args({46, 1, 0})->Args({20, 0, 1})->Args({46, 0, 1})->Args({20, 1, 1})->Args({46, 1, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
// BM_Step: {n, gap certificates}
BENCHMARK(BM_Step)->Args({20, 0})->Args({20, 1})->Args({46, 0})->Args({46, 1})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
