#include "app/run/frame_surface.hpp"

#include "sim/surface.hpp"

namespace fracture::app {

std::vector<BodySurface> extractSurfaces(const sim::World& world) {
  std::vector<BodySurface> out;
  for (const sim::Body& body : world.bodies) {
    // Closed 2-manifolds: a node where separate fans of faces meet is one vertex per fan.
    const sim::ManifoldSurface m = sim::manifoldSurface(body.mesh);
    BodySurface s;
    s.vertices.reserve(m.vertexNode.size());
    for (int32_t node : m.vertexNode) s.vertices.push_back(body.mesh.world[node].cast<float>());
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
      s.triangles.push_back({uint32_t(m.corners[f][0]), uint32_t(m.corners[f][1]), uint32_t(m.corners[f][2])});
      s.fracture.push_back(m.faces[f].fracture ? 1 : 0);
      s.material.push_back(static_cast<uint8_t>(body.mesh.elementMaterial(static_cast<std::size_t>(m.faces[f].element))));
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace fracture::app
