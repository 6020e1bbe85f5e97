#pragma once
// The one entry point the app calls per frame:
//
//   auto renderer = fracture::render::makeRenderer(Backend::Embree);
//   Image linear = renderer->render(meshes, settings);
//   writePng(path, toSrgb8(linear), {{"Scene", name}, {"Frame", "12"}});
//
// A Renderer owns its device / GL context; it is not thread-safe (one render call at
// a time per instance) but parallelizes each frame internally (TBB for Embree,
// llvmpipe threads for OSMesa). Make it once and reuse it for every frame.

#include "render/image.hpp"
#include "render/render_settings.hpp"
#include "render/surface_mesh.hpp"

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace fracture::render {

// What happened in the last render() call, for logs and tests.
struct RenderStats {
  size_t trianglesDrawn = 0;
  size_t nonFiniteTriangles = 0;   // skipped because a vertex was NaN or inf
  size_t degenerateTriangles = 0;  // skipped because of zero area
  size_t nonFiniteSamples = 0;     // shading produced NaN/inf; the sample counted black
  size_t primaryRays = 0;          // Embree: camera rays (0 for OSMesa)
  size_t secondaryRays = 0;        // Embree: shadow and occlusion rays
  double sceneBuildSeconds = 0.0;  // BVH / vertex upload
  double drawSeconds = 0.0;        // tracing / rasterizing and readback
};

class Renderer {
 public:
  virtual ~Renderer();
  // Linear RGB image of settings.width x settings.height. Throws std::invalid_argument
  // for malformed meshes or settings, std::runtime_error for device failures.
  virtual Image render(std::span<const SurfaceMesh> meshes, const RenderSettings& settings) = 0;
  virtual Backend backend() const = 0;
  const RenderStats& lastStats() const { return stats_; }

 protected:
  RenderStats stats_;
};

// Throws std::runtime_error naming the backend and the CMake option if it was not
// compiled in (FRACTURE_WITH_EMBREE / FRACTURE_WITH_OSMESA), or if its device fails
// to start.
std::unique_ptr<Renderer> makeRenderer(Backend backend);
bool backendAvailable(Backend backend);
const char* backendName(Backend backend);
// "embree" / "osmesa" (case-insensitive); throws std::invalid_argument otherwise.
Backend parseBackend(const std::string& name);

}  // namespace fracture::render
