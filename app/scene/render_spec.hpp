#pragma once
// The scene's `render:` section as a typed spec (read by
// app/scene/render_settings_loader.hpp).
#include <map>
#include <string>

#include "render/render_settings.hpp"

namespace fracture::app {

struct RenderSpec {
  render::RenderSettings settings;  // backend, size, samples, lights, materials
  bool cameraAuto = true;           // frame the bodies once, from frame 0 and the ground
  // Per-body material overrides by body name; resolved against the bodies by the run.
  std::map<std::string, render::Material> bodyMaterials;
  // Looks by the name of a material under the scene's `materials:` (`render:
  // by_material:`): the outer faces of elements of that material, in any body. They win
  // over the body's look, so a wall of bricks in mortar shows its bricks.
  std::map<std::string, render::Material> materialLooks;
  // The section's YAML text as written (empty: no section): a run saves it, with its
  // command-line overrides, for `fracture render` (app/run/render_manifest.hpp), which
  // reads it back through the same loader.
  std::string section;
};

}  // namespace fracture::app
