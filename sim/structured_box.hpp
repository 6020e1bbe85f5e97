#pragma once
// A structured tetrahedral mesh of a box: nx * ny * nz cubes, each split into six
// tetrahedra around its main diagonal (conforming across cubes, all positively
// oriented). Halving the cube size halves every element, which clean convergence
// studies and tests need; gmsh's unstructured meshes are for scenes.
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// Nodes at rest (world = material) with the box's minimum corner at the origin, m.
// Not initialized: place the nodes, then call TetMesh::initialize(material).
TetMesh structuredBox(int nx, int ny, int nz, const Vec3& size);

}  // namespace fracture::sim
