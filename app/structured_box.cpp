#include "app/structured_box.hpp"

#include <algorithm>
#include <cmath>

#include "sim/error.hpp"

namespace fracture::app {

sim::TetMesh structuredBoxMesh(const BodySpec& spec, const sim::Material& material, double meshSize) {
  if (spec.shape.type != Shape::Type::Box)
    throw inputError(spec.where + ": --structured meshes only box bodies; '" + spec.name + "' is not a box");
  const Vec3 size = spec.shape.size;
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, int(std::lround(size[a] / meshSize)));
  sim::TetMesh mesh;
  auto id = [&](int i, int j, int k) { return int32_t((k * (n[1] + 1) + j) * (n[0] + 1) + i); };
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        const Vec3 u = Vec3(size.x() * i / n[0], size.y() * j / n[1], size.z() * k / n[2]) - size / 2;
        const Vec3 local = spec.shape.placement.orientation * u + spec.shape.placement.position;
        const Vec3 x = spec.placement.orientation * local + spec.placement.position;
        const int32_t node = mesh.addNode(x);
        mesh.velocity[node] = spec.velocity + spec.angularVelocity.cross(x - spec.placement.position);
      }
  // Corner c of a cube: bit 0 -> +x, bit 1 -> +y, bit 2 -> +z; the six axis paths
  // from corner 0 to corner 7 give the six tetrahedra.
  const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        auto corner = [&](int c) { return id(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)); };
        for (const auto& p : paths) {
          sim::Tet t = {corner(0), corner(p[0]), corner(p[1]), corner(7)};
          const auto& x = mesh.material;
          if (sim::signedVolume(x[t[0]], x[t[1]], x[t[2]], x[t[3]]) < 0) std::swap(t[1], t[2]);
          mesh.elements.push_back(t);
        }
      }
  mesh.initialize(material);
  for (const sim::FixedRegion& f : spec.fixed) sim::fixNodes(mesh, f);
  return mesh;
}

}  // namespace fracture::app
