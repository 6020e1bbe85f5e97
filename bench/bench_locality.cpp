// Does renumbering a gmsh mesh for locality (sim/mesh_order.hpp) speed the force pass?
// The force pass (element-steps per second) on a gmsh bowl of ~27k elements, as the
// mesher numbered it, Morton-reordered, and randomly shuffled (a worst case), at 1 and 2
// threads.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "app/mesh_io/meshing.hpp"
#include "sim/internal_force.hpp"
#include "sim/mesh_order.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;

namespace {

enum Order { AsMeshed = 0, Reordered = 1, Shuffled = 2 };

const app::RawTetMesh& bowl() {
  static const app::RawTetMesh raw = [] {
    app::Shape s;
    s.type = app::Shape::Type::Bowl;
    s.radius = 0.1;
    s.thickness = 0.015;
    return app::meshShape(s, 0.0045);
  }();
  return raw;
}

sim::TetMesh meshIn(Order order, const sim::Material& mat) {
  app::RawTetMesh raw = bowl();
  if (order == Reordered) sim::reorderForLocality(raw.nodes, raw.elements);
  if (order == Shuffled) {
    std::mt19937 rng(3);
    std::vector<int32_t> perm(raw.nodes.size());
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    std::vector<sim::Vec3> nodes(raw.nodes.size());
    for (std::size_t i = 0; i < perm.size(); ++i) nodes[perm[i]] = raw.nodes[i];
    raw.nodes = nodes;
    for (sim::Tet& t : raw.elements)
      for (int32_t& v : t) v = perm[v];
    std::shuffle(raw.elements.begin(), raw.elements.end(), rng);
  }
  sim::TetMesh m;
  for (const sim::Vec3& p : raw.nodes) m.addNode(p);
  m.elements = raw.elements;
  m.initialize(mat);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1e-5, 1e-5);
  for (auto& x : m.world) x += sim::Vec3(u(rng), u(rng), u(rng));
  return m;
}

void BM_BowlForces(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, state.range(0));
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.phi = 1;
  mat.psi = 1;
  const sim::TetMesh mesh = meshIn(static_cast<Order>(state.range(1)), mat);
  sim::ForceScratch scratch;
  std::vector<sim::Vec3> force(mesh.nodeCount());
  for (auto _ : state) {
    std::fill(force.begin(), force.end(), sim::Vec3::Zero());
    benchmark::DoNotOptimize(sim::addInternalForces(mesh, mat, scratch, force));
  }
  state.counters["element_steps_per_s"] =
      benchmark::Counter(double(mesh.elementCount()) * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["elements"] = double(mesh.elementCount());
}
BENCHMARK(BM_BowlForces)
    ->ArgsProduct({{1, 2}, {AsMeshed, Reordered, Shuffled}})
    ->ArgNames({"threads", "order"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
