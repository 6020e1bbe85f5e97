// Render cost per frame at 1280x720 for ~100k triangles (five icospheres of 20,480
// faces, every 7th face tagged Fracture), per backend, at 1 and 16 samples per pixel;
// and the target case, Embree at 4 samples per pixel with sun shadows and sky
// occlusion on (the default settings), which should take at most 1 s.
// Counters: rays_per_s (Embree: camera + shadow + occlusion rays), build_ms (BVH or
// vertex upload), triangles.
//
//   ./build-render/bench/bench_render
//
// Names read BM_RenderFrame/<backend>/<spp>/<threads>.

#include "render/renderer.hpp"
#include "tests/render/test_meshes.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <memory>

namespace fr = fracture::render;

namespace {

std::vector<fr::SurfaceMesh> hundredThousandTriangles() {
  std::vector<fr::SurfaceMesh> meshes;
  for (int i = 0; i < 5; ++i) {
    fr::SurfaceMesh sphere = fr::testing::makeSphere({0.25f * float(i - 2), 0.1f * float(i % 2), 0.1f}, 0.1f, 5);
    for (size_t t = 0; t < sphere.tags.size(); t += 7) sphere.tags[t] = fr::SurfaceTag::Fracture;
    meshes.push_back(std::move(sphere));
  }
  return meshes;
}

void BM_RenderFrame(benchmark::State& state) {
  const auto backend = state.range(0) == 0 ? fr::Backend::Embree : fr::Backend::OSMesa;
  // Third argument: TBB thread limit (0 = all cores). One thread gives a figure that
  // other work on the shared machine disturbs least. llvmpipe ignores it.
  std::unique_ptr<tbb::global_control> threads;
  if (state.range(2) > 0)
    threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, size_t(state.range(2)));
  if (!fr::backendAvailable(backend)) {
    state.SkipWithError("backend not compiled in");
    return;
  }
  const auto meshes = hundredThousandTriangles();
  fr::RenderSettings settings;  // defaults: 1280x720, soft sun shadows, 2 occlusion rays per sample
  settings.samplesPerPixel = int(state.range(1));
  if (settings.width != 1280 || settings.height != 720 || !settings.sky.ambientOcclusion) {
    state.SkipWithError("defaults changed: not the 1280x720 shadow + occlusion frame this measures");
    return;
  }
  auto renderer = fr::makeRenderer(backend);
  double rays = 0.0, buildSeconds = 0.0;
  for (auto _ : state) {
    fr::Image image = renderer->render(meshes, settings);
    benchmark::DoNotOptimize(image.rgb.data());
    const auto& stats = renderer->lastStats();
    rays += double(stats.primaryRays + stats.secondaryRays);
    buildSeconds += stats.sceneBuildSeconds;
  }
  state.counters["rays_per_s"] = benchmark::Counter(rays, benchmark::Counter::kIsRate);
  state.counters["build_ms"] = 1e3 * buildSeconds / double(state.iterations());
  state.counters["triangles"] = double(renderer->lastStats().trianglesDrawn);
  state.SetLabel(fr::backendName(backend));
}

// Args: backend (0 = Embree, 1 = OSMesa), samples per pixel, thread limit.
BENCHMARK(BM_RenderFrame)
    ->ArgsProduct({{0, 1}, {1, 16}, {0}})
    ->Args({0, 16, 1})
    ->Args({0, 4, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
