#pragma once
// Turns a body's shape into a tetrahedral mesh: primitives and CSG through gmsh's
// OpenCASCADE kernel, closed triangle surfaces (STL, OBJ) through gmsh's discrete
// remeshing, and tetrahedral files (.msh v4 ASCII, TetGen .node/.ele) read directly.
#include <string>

#include "app/scene/scene.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::app {

// Nodes and elements in the body frame (material positions only), validated:
// every element positively oriented and non-degenerate, no unreferenced node.
struct RawTetMesh {
  std::vector<Vec3> nodes;
  std::vector<sim::Tet> elements;
};

RawTetMesh meshShape(const Shape& shape, double meshSize);

// Rejects out-of-range indices, degenerate and (in a mixed-orientation mesh) inverted
// elements naming `source` and the element's 1-based id; flips a mesh that is
// consistently negatively oriented; drops unreferenced nodes.
void validateTetMesh(RawTetMesh& mesh, const std::string& source);

}  // namespace fracture::app
