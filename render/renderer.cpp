#include "render/renderer.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace fracture::render {

// Defined in embree_renderer.cpp / osmesa_renderer.cpp when compiled in.
#ifdef FRACTURE_HAVE_EMBREE
std::unique_ptr<Renderer> makeEmbreeRenderer();
#endif
#ifdef FRACTURE_HAVE_OSMESA
std::unique_ptr<Renderer> makeOsMesaRenderer();
#endif

Renderer::~Renderer() = default;

const char* backendName(Backend backend) {
  return backend == Backend::Embree ? "embree" : "osmesa";
}

Backend parseBackend(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (lower == "embree") return Backend::Embree;
  if (lower == "osmesa") return Backend::OSMesa;
  throw std::invalid_argument("render: unknown backend '" + name + "' (expected embree or osmesa)");
}

bool backendAvailable(Backend backend) {
  switch (backend) {
    case Backend::Embree:
#ifdef FRACTURE_HAVE_EMBREE
      return true;
#else
      return false;
#endif
    case Backend::OSMesa:
#ifdef FRACTURE_HAVE_OSMESA
      return true;
#else
      return false;
#endif
  }
  return false;
}

std::unique_ptr<Renderer> makeRenderer(Backend backend) {
  switch (backend) {
    case Backend::Embree:
#ifdef FRACTURE_HAVE_EMBREE
      return makeEmbreeRenderer();
#else
      throw std::runtime_error("render: the embree backend was not compiled in (configure with -DFRACTURE_WITH_EMBREE=ON)");
#endif
    case Backend::OSMesa:
#ifdef FRACTURE_HAVE_OSMESA
      return makeOsMesaRenderer();
#else
      throw std::runtime_error("render: the osmesa backend was not compiled in (configure with -DFRACTURE_WITH_OSMESA=ON)");
#endif
  }
  throw std::invalid_argument("render: unknown backend");
}

}  // namespace fracture::render
