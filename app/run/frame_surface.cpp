#include "app/run/frame_surface.hpp"

#include "sim/surface.hpp"

namespace fracture::app {

std::vector<BodySurface> extractSurfaces(const sim::World& world) {
  std::vector<BodySurface> out;
  for (const sim::Body& body : world.bodies) {
    BodySurface s;
    std::vector<int32_t> remap(body.mesh.nodeCount(), -1);
    for (const sim::BoundaryFace& f : sim::boundaryFaces(body.mesh)) {
      std::array<uint32_t, 3> t;
      for (int k = 0; k < 3; ++k) {
        int32_t& r = remap[f.nodes[k]];
        if (r < 0) {
          r = static_cast<int32_t>(s.vertices.size());
          s.vertices.push_back(body.mesh.world[f.nodes[k]].cast<float>());
        }
        t[k] = static_cast<uint32_t>(r);
      }
      s.triangles.push_back(t);
      s.fracture.push_back(f.fracture ? 1 : 0);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace fracture::app
