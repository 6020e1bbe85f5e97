#pragma once
// The part of a tet mesh that can touch anything: the boundary faces (a face no other
// element shares: original surface or crack surface alike), the elements with a node on
// them, and the boundary nodes with their share of the boundary area.
//
// Why elements with a boundary node rather than with a boundary face: an element that
// reaches the surface only at a vertex or an edge still holds part of the volume just
// under it (near a surface vertex every element around it does). Leaving those out lost
// 4% of the overlap of two flat faces pressed together on a box mesh, and made the force
// depend on the tessellation; with them the force is k A d to 1.5e-4.
#include <cstdint>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::collide {

struct MeshBoundary {
  std::vector<int32_t> elements;  ///< ascending ids of elements with at least one boundary node
  std::vector<uint8_t> faceMask;  ///< [element of the mesh] bit f: local face f (opposite node f) is boundary
  std::vector<int32_t> nodes;     ///< ascending ids of nodes on a boundary face
  /// Per entry of `nodes`: a third of the material area of each boundary face through the
  /// node, m^2 (the areas sum to the boundary's area; a node's pressure x its area is its
  /// share of a pressure on the surface).
  std::vector<double> nodeArea;
};

/// Found by sorting the element faces by their node triples: O(E log E).
MeshBoundary meshBoundary(const sim::TetMesh& mesh);

}  // namespace fracture::collide
