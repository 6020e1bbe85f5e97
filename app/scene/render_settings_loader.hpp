#pragma once
// The scene's `render:` section -> render::RenderSettings (and which parts are auto).
#include <yaml-cpp/yaml.h>

#include <string>

#include "app/scene/render_spec.hpp"

namespace fracture::app {

// `node` may be nullptr (no render section: every default). Errors name file:line:column.
RenderSpec loadRenderSpec(const std::string& file, const YAML::Node* node);

}  // namespace fracture::app
