#pragma once
// Command-line overrides of a scene's render settings (--resolution, --spp, --backend).
#include <string>

#include "render/render_settings.hpp"

namespace fracture::app {

// 0 or empty leaves the scene's value. Throws Error(Input) for an unknown backend.
void applyRenderOverrides(render::RenderSettings& s, int width, int height, int spp, const std::string& backend);
// Parses "WIDTHxHEIGHT"; false if malformed.
bool parseResolution(const std::string& text, int& width, int& height);

}  // namespace fracture::app
