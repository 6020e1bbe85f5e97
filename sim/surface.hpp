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
  int8_t local = 0;              // the element's local face (kTetFaces)
};

// Boundary faces in a deterministic order (by element, then local face).
std::vector<BoundaryFace> boundaryFaces(const TetMesh& mesh);

// The boundary as closed 2-manifolds: every edge of `corners` in exactly two faces, the
// faces around every vertex one fan. Where a crack front meets the outer surface, wedges
// of solid can touch along an edge only: the mesh's boundary there has four faces at the
// edge. The faces at such an edge are joined across the empty gaps between the wedges
// (found by walking through the elements around the edge and ordered by angle), as if
// the wedges were pulled apart; a node where several fans of faces then meet gets one
// surface vertex per fan.
struct ManifoldSurface {
  std::vector<BoundaryFace> faces;              // as boundaryFaces()
  std::vector<std::array<int32_t, 3>> corners;  // per face, its three surface vertices
  std::vector<int32_t> vertexNode;              // per surface vertex, its mesh node
};
ManifoldSurface manifoldSurface(const TetMesh& mesh);

}  // namespace fracture::sim
