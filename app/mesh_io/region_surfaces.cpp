#include "app/mesh_io/region_surfaces.hpp"

#include "app/mesh_io/surface_file.hpp"
#include "sim/error.hpp"

namespace fracture::app {

std::vector<std::shared_ptr<const sim::SurfaceInside>> regionSurfaces(const BodySpec& body) {
  std::vector<std::shared_ptr<const sim::SurfaceInside>> out;
  bool any = false;
  for (const MaterialRegion& region : body.regions) {
    const Shape& shape = region.shape;
    if (shape.type != Shape::Type::SurfaceFile) {
      out.push_back(nullptr);
      continue;
    }
    any = true;
    try {
      const TriangleSurface surface = readSurfaceFile(shape.path, shape.scale);
      requireClosedSurface(surface, shape.path);
      requireOutwardSurface(surface, shape.path);
      out.push_back(std::make_shared<const sim::SurfaceInside>(surface.vertices, surface.triangles));
    } catch (const Error& e) {
      throw inputError(shape.where + ": " + region.key + ".shape.path must name a closed, outward-facing " +
                       "triangle surface: " + e.what());
    }
  }
  if (!any) out.clear();
  return out;
}

}  // namespace fracture::app
