#pragma once
// Pinched nodes: a node whose elements fall into groups that share no face through it,
// so two pieces of the body hang together at that one point (or along one edge).
//
// Why (a departure from the paper): a crack that runs past a node on every side but
// never through it leaves the node's star face-disconnected. The material connection
// there has zero area, so a stress-based test cannot be relied on to cut it: each split
// near the point bisects elements and makes them smaller, the force they put on the node
// shrinks with their area, and the node never reaches the toughness again. Measured on
// scenes/wall_heavy.yaml before this: 1 fragment at the end, but 257 pieces apart but
// for single nodes. A meshed solid has a face-connected star at every node, so such a
// star is made by fracture alone, and separating it changes no position or element:
// each extra face-connected group gets its own copy of the node (a node split without
// remeshing). The group holding the node's lowest element keeps the old index.
#include <cstdint>
#include <vector>

#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// Number of face-connected groups of the elements around `node` (0 for an unused node).
// Two elements are connected when they share a face through the node (three nodes).
int starGroups(const TetMesh& mesh, int32_t node);

struct PinchSeparation {
  int separatedNodes = 0;                // pinched nodes separated
  std::vector<int32_t> newNodes;         // copies made, ascending
  std::vector<int32_t> touchedElements;  // elements whose nodes changed, ascending
  std::vector<int32_t> touchedNodes;     // nodes whose incidence or mass changed, ascending
};

// Separates every pinched node among `candidates` (any order, duplicates allowed), and
// then the nodes of the elements it rewrote (separating one node can pinch a neighbour
// that shared an edge with it), until none is left. Masses of the touched nodes are
// recomputed (eq. 25); element caches are unchanged since material positions are.
PinchSeparation separatePinchedNodes(TetMesh& mesh, const Materials& material, std::vector<int32_t> candidates);

}  // namespace fracture::sim
