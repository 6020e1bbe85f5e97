#pragma once
// Which element pairs of one body self contact leaves out: those near each other in the
// mesh, not only in space. In a conforming mesh whose elements are not inverted, two
// elements that share a node, or that have nodes joined by an edge, cannot overlap with
// volume; any overlap found between them is the discretisation (a remeshed element
// poking a sliver into its neighbour by rounding, an element squashed flat) and a penalty
// there pushes one piece of continuum against itself: it fought the elastic forces and
// pumped energy into slab_pull after its first cracks (issue 4). After a crack the two
// faces' nodes are no longer joined by edges except at the crack front, so the faces
// still collide everywhere but within one element of the front, which elasticity holds.
//
// It also prunes most candidates: in a slab two elements thick every element reaches
// the surface, and the pairs whose boxes touch but whose nodes are not shared are almost
// all pairs one edge apart (60k of 65k on slab_pull).
#include <cstdint>
#include <span>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::collide {

/// Per node, the sorted ids of the nodes it shares an element with (itself excluded).
struct NodeNeighbours {
  std::vector<std::vector<int32_t>> of;  ///< [node]
  bool empty() const { return of.empty(); }
};

/// From the mesh's node-element incidence (which must be current).
NodeNeighbours nodeNeighbours(const sim::TetMesh& mesh);

/// After a local change: the lists of the `touched` nodes (every node of an element
/// added, removed or changed, old version and new: no other node's edges changed) are
/// found again and new nodes added; equal to nodeNeighbours(mesh).
void updateNodeNeighbours(const sim::TetMesh& mesh, NodeNeighbours& neighbours, std::span<const int32_t> touched);

/// True if elements e and f share a node, or a node of e and a node of f lie on one edge
/// (share an element).
bool nearInMesh(const NodeNeighbours& neighbours, const sim::TetMesh& mesh, int32_t e, int32_t f);

}  // namespace fracture::collide
