#pragma once
// The scene's `render:` section -> render::RenderSettings (and which parts are auto).
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "render/render_settings.hpp"

namespace fracture::app {

struct RenderSpec {
  render::RenderSettings settings;  // backend, size, samples, lights, materials
  bool cameraAuto = true;           // frame the bodies once, from frame 0 and the ground
  // Per-body material overrides by body name; resolved against the bodies by the run.
  std::map<std::string, render::Material> bodyMaterials;
};

// `node` may be nullptr (no render section: every default). Errors name file:line:column.
RenderSpec loadRenderSpec(const std::string& file, const YAML::Node* node);

}  // namespace fracture::app
