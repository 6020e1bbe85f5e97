#pragma once
// A structured tetrahedral mesh of a box: n_x n_y n_z cubes (n = size / meshSize,
// rounded, at least 1), each split into six tetrahedra around its main diagonal,
// conforming across cubes. Unlike gmsh's unstructured meshes, halving meshSize halves
// every element, so measured spatial convergence orders are clean (`fracture study
// --structured`).
#include "app/scene/scene.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::app {

// The box of `spec` (shape type Box) placed in the world, at rest, with its velocity
// field and fixed nodes as buildWorld sets them; masses from `material`.
sim::TetMesh structuredBoxMesh(const BodySpec& spec, const sim::Material& material, double meshSize);

}  // namespace fracture::app
