#include "render/surface_mesh.hpp"

namespace fracture::render {

Bounds computeBounds(std::span<const SurfaceMesh> meshes) {
  Bounds bounds;
  for (const SurfaceMesh& mesh : meshes) {
    for (const auto& tri : mesh.triangles) {
      for (uint32_t v : tri) {
        if (v < mesh.positions.size() && mesh.positions[v].allFinite()) bounds.extend(mesh.positions[v]);
      }
    }
  }
  return bounds;
}

}  // namespace fracture::render
