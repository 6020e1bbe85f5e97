#include "app/mesh_io/structured_box.hpp"

#include <algorithm>
#include <cmath>

#include "sim/error.hpp"
#include "sim/structured_box.hpp"

namespace fracture::app {

RawTetMesh structuredBoxMesh(const Shape& shape, double meshSize, const MeshBudget& budget) {
  if (shape.type != Shape::Type::Box)
    throw inputError(shape.where + ": --structured meshes only box bodies; this shape is not a box");
  const Vec3 size = shape.size;
  requireElementEstimate(shape.where, size.prod(), meshSize, budget);
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, int(std::lround(size[a] / meshSize)));
  const sim::TetMesh box = sim::structuredBox(n[0], n[1], n[2], size);
  RawTetMesh raw;
  raw.nodes.reserve(box.nodeCount());
  // Centred like gmsh's box, then the shape's placement in the body.
  for (const Vec3& u : box.material)
    raw.nodes.push_back(shape.placement.orientation * (u - size / 2) + shape.placement.position);
  raw.elements = box.elements;
  return raw;
}

}  // namespace fracture::app
