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

// The initial mesh's budget when the scene's limits give no max_elements. `fracture
// check` peaked at 379 MB for 472k gmsh elements (about 800 bytes each), so this is
// about 1.6 GB and a couple of minutes of gmsh.
inline constexpr std::size_t kDefaultElementBudget = 2000000;
// Tetrahedra gmsh makes per cell of volume mesh_size^3 (Mesh.MeshSizeMax = h, MeshSizeMin
// = 0.2 h): measured 4.5 (1 m box, h = 0.025) to 9.0 (a 0.1 m slab, h = 0.1), lowest on
// fine meshes. The low end, so the estimate refuses only meshes surely over budget.
inline constexpr double kElementsPerCell = 4.5;

// Whose mesh it is (for messages) and how many elements it may have.
struct MeshBudget {
  std::string body = "the body";
  std::size_t maxElements = kDefaultElementBudget;
  std::string limitName = "the default budget (no limits.max_elements given)";  // where maxElements comes from
};

// Throws Error(Input) at `where` if kElementsPerCell * volume / meshSize^3 exceeds the
// budget, naming the body, the estimate, the budget and the mesh_size that would fit.
void requireElementEstimate(const std::string& where, double volume, double meshSize, const MeshBudget& budget);

// The budget of the scene's body: limits.max_elements (or kDefaultElementBudget) less
// the `elementsBefore` of the bodies meshed before it.
MeshBudget meshBudget(const Scene& scene, const BodySpec& body, std::size_t elementsBefore);

RawTetMesh meshShape(const Shape& shape, double meshSize, const MeshBudget& budget = {});

// Rejects out-of-range indices, degenerate and (in a mixed-orientation mesh) inverted
// elements naming `source` and the element's 1-based id; flips a mesh that is
// consistently negatively oriented; drops unreferenced nodes.
void validateTetMesh(RawTetMesh& mesh, const std::string& source);

}  // namespace fracture::app
