#pragma once
// The boundary surface of a tetrahedral mesh: faces no other element shares, each
// tagged as original surface or fracture surface (docs/method.md sec. 6).
#include <array>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct BoundaryFace {
  std::array<int32_t, 3> nodes;  // outward-oriented (counter-clockwise seen from outside)
  int32_t element;
  bool fracture;                 // true: crack surface; false: original surface
};

// Boundary faces in a deterministic order (by element, then local face).
std::vector<BoundaryFace> boundaryFaces(const TetMesh& mesh);

}  // namespace fracture::sim
