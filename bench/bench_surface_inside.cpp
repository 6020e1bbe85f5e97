// The mesh region's inside test (sim/surface_inside.hpp): points per second against an
// icosphere of 320, 1280 and 5120 triangles, at points uniform in its bounding box (each
// one a full pass of solid angles; points outside the box return at once and are not
// measured here). A body's mesh region costs one such test per element at load.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "sim/surface_inside.hpp"
#include "support/closed_surfaces.hpp"

namespace {

using fracture::sim::Vec3;

void BM_SurfaceInsideContains(benchmark::State& state) {
  const int levels = static_cast<int>(state.range(0));
  const fracture::test::ClosedSurface ball = fracture::test::icosphere(0.1, levels);
  const fracture::sim::SurfaceInside inside(ball.vertices, ball.triangles);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  std::vector<Vec3> points(1024);
  for (Vec3& p : points) p = Vec3(u(rng), u(rng), u(rng));
  std::size_t k = 0, in = 0;
  for (auto _ : state) {
    in += inside.contains(points[k]);
    k = (k + 1) % points.size();
  }
  benchmark::DoNotOptimize(in);
  state.SetItemsProcessed(state.iterations());
  state.counters["triangles"] = static_cast<double>(ball.triangles.size());
}
BENCHMARK(BM_SurfaceInsideContains)->Arg(2)->Arg(3)->Arg(4);

}  // namespace

BENCHMARK_MAIN();
