#pragma once
// A structured tetrahedral mesh of a box: n_x n_y n_z cubes (n = size / meshSize,
// rounded, at least 1), each split into six tetrahedra around its main diagonal,
// conforming across cubes. Unlike gmsh's unstructured meshes, halving meshSize halves
// every element, so measured spatial convergence orders are clean (`fracture study
// --structured`). The world builder places it like any other mesh
// (app/run/world_builder.cpp, BuildOptions::structuredBoxes).
#include "app/mesh_io/meshing.hpp"

namespace fracture::app {

// The box `shape` (type Box) in the body frame, its own placement applied, as
// meshShape returns a mesh. Error(Input) naming the body's shape if it is not a box.
RawTetMesh structuredBoxMesh(const Shape& shape, double meshSize, const MeshBudget& budget = {});

}  // namespace fracture::app
