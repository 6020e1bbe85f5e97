#pragma once
// The part of a tet mesh that can touch anything: elements with a boundary face (a face no
// other element shares: original surface or crack surface alike), and the boundary nodes
// with their share of the boundary area.
#include <cstdint>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::collide {

struct MeshBoundary {
  std::vector<int32_t> elements;  ///< ascending ids of elements with at least one boundary face
  std::vector<int32_t> nodes;     ///< ascending ids of nodes on a boundary face
  /// Per entry of `nodes`: a third of the material area of each boundary face through the
  /// node, m^2 (the areas sum to the boundary's area; a node's pressure x its area is its
  /// share of a pressure on the surface).
  std::vector<double> nodeArea;
};

/// Found by sorting the element faces by their node triples: O(E log E).
MeshBoundary meshBoundary(const sim::TetMesh& mesh);

}  // namespace fracture::collide
