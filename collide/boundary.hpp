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
#include <array>
#include <cstdint>
#include <span>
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
  std::vector<std::array<int32_t, 3>> faces;  ///< boundary faces, node ids, counter-clockwise seen from outside
  std::vector<int32_t> nodeIndex;             ///< [mesh node] its index in `nodes`, -1 if not on the boundary
};

/// Per entry of boundary.nodes: a third of the area-weighted outward normal of each
/// boundary face through the node, at the current world positions, m^2. A pressure p
/// along a contact normal n pushes node i with p max(0, -n . out[i]): the area the node's
/// surface presents to the contact (faces edge-on to it, like a block's sides against a
/// floor, count for nothing).
void nodeAreaNormals(const sim::TetMesh& mesh, const MeshBoundary& boundary, std::vector<sim::Vec3>& out);

/// From the mesh's node-element incidence (which must be current): O(E). Faces and
/// areas are listed in element order.
MeshBoundary meshBoundary(const sim::TetMesh& mesh);

/// The same after a local change: the face bits of the `recheck` elements are found
/// again (every element with a node that an added, removed or changed element had or
/// has: no other face can have gained or lost its neighbour), the rest kept, and the
/// lists assembled anew in O(E + N); equal to meshBoundary(mesh).
void updateMeshBoundary(const sim::TetMesh& mesh, MeshBoundary& boundary, std::span<const int32_t> recheck);

}  // namespace fracture::collide
