#include "app/mesh_io/structured_box.hpp"

#include <algorithm>
#include <cmath>

#include "sim/error.hpp"
#include "sim/structured_box.hpp"

namespace fracture::app {

sim::TetMesh structuredBoxMesh(const BodySpec& spec, const sim::Material& material, double meshSize) {
  if (spec.shape.type != Shape::Type::Box)
    throw inputError(spec.where + ": --structured meshes only box bodies; '" + spec.name + "' is not a box");
  const Vec3 size = spec.shape.size;
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, int(std::lround(size[a] / meshSize)));
  sim::TetMesh mesh = sim::structuredBox(n[0], n[1], n[2], size);
  for (std::size_t i = 0; i < mesh.nodeCount(); ++i) {
    const Vec3 local = spec.shape.placement.orientation * (mesh.material[i] - size / 2) + spec.shape.placement.position;
    const Vec3 x = spec.placement.orientation * local + spec.placement.position;
    mesh.material[i] = mesh.world[i] = x;
    mesh.velocity[i] = spec.velocity + spec.angularVelocity.cross(x - spec.placement.position);
  }
  mesh.initialize(material);
  for (const sim::FixedRegion& f : spec.fixed) sim::fixNodes(mesh, f);
  return mesh;
}

}  // namespace fracture::app
