#include "app/run/render_overrides.hpp"

#include <cstdio>

#include "sim/error.hpp"

namespace fracture::app {

void applyRenderOverrides(render::RenderSettings& s, int width, int height, int spp, const std::string& backend) {
  if (width > 0) s.width = width;
  if (height > 0) s.height = height;
  if (spp > 0) s.samplesPerPixel = spp;
  if (backend == "embree")
    s.backend = render::Backend::Embree;
  else if (backend == "osmesa")
    s.backend = render::Backend::OSMesa;
  else if (!backend.empty())
    throw inputError("--backend must be embree or osmesa, got '" + backend + "'");
}

bool parseResolution(const std::string& text, int& width, int& height) {
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &extra) != 3 || (x != 'x' && x != 'X')) return false;
  return width >= 16 && height >= 16 && width <= 8192 && height <= 8192;
}

}  // namespace fracture::app
