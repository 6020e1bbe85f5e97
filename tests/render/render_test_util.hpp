#pragma once
// Helpers shared by the render tests: settings for small fast frames and golden files.

#include "render/image.hpp"
#include "render/render_settings.hpp"
#include "render/renderer.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fracture::render::testing {

// Small and few samples so the whole suite stays fast on 2 cores.
inline RenderSettings smallSettings(int width = 96, int height = 72, int spp = 4) {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.samplesPerPixel = spp;
  s.sky.aoSamples = 1;
  return s;
}

// The backends compiled into this build (CMake options can leave one out).
inline std::vector<Backend> availableBackends() {
  std::vector<Backend> out;
  for (Backend b : {Backend::Embree, Backend::OSMesa})
    if (backendAvailable(b)) out.push_back(b);
  return out;
}

#define FRACTURE_REQUIRE_BACKEND(b) \
  if (!::fracture::render::backendAvailable(b)) GTEST_SKIP() << backendName(b) << " not compiled in"

inline std::string goldenPath(const std::string& name) {
  return std::string(FRACTURE_SOURCE_DIR) + "/tests/golden/" + name;
}

// FRACTURE_UPDATE_GOLDEN=1 rewrites the reference images instead of comparing.
inline bool updateGoldens() {
  const char* v = std::getenv("FRACTURE_UPDATE_GOLDEN");
  return v && std::string(v) == "1";
}

inline std::filesystem::path freshTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("fracture_render_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace fracture::render::testing
