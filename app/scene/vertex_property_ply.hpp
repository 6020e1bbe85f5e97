#pragma once
// A triangle surface with one scalar per vertex, read from an ASCII PLY file's vertex
// property (for a toughness field's surface factor, sim/toughness_field.hpp): the
// properties x, y, z and the named one of element `vertex`, and the list property
// vertex_indices (or vertex_index) of element `face`, polygons split into fans. Other
// elements and properties are skipped. Binary PLY is refused, saying so (no Debian
// library reads arbitrary PLY properties; gmsh's reader drops them in binary files and
// reports no lines). Every error names the file and line and what was expected.
// It lives in scene/ (not mesh_io/) because the scene's loader reads it (the rooms of
// app/ depend downward only, docs/design.md).
#include <array>
#include <string>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::app {

struct PropertySurface {
  struct {
    std::vector<sim::Vec3> vertices;                // m, scaled by `scale`, not welded
    std::vector<std::array<int32_t, 3>> triangles;  // indices into vertices
  } surface;
  std::vector<double> values;  // the property at each vertex
  std::vector<int> valueLine;  // the file line of each vertex, for messages about its value
};

PropertySurface readVertexPropertyPly(const std::string& path, const std::string& property, double scale);
PropertySurface parseVertexPropertyPly(const std::string& text, const std::string& path, const std::string& property,
                                       double scale);

}  // namespace fracture::app
