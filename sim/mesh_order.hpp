#pragma once
// Renumbering a freshly meshed body for memory locality. Nodes are ordered along a
// Morton (Z-order) curve of their positions, elements along the same curve of their
// centroids, so elements that share nodes sit close in memory: the force pass's gathers
// of node positions and the per-node gathers of element corners then mostly hit cache.
// Applied once, before TetMesh::initialize (app/run/world_builder.cpp). The order is a pure
// function of the positions and the input order (ties keep it), so runs stay
// deterministic for any thread count; it changes the summation order relative to the
// mesher's numbering, hence the last bits of results.
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

// Permutes `nodes` (#N positions, m) and renumbers and permutes `elements` (#E) in place.
// Returns newFromOld for the nodes (#N).
std::vector<int32_t> reorderForLocality(std::vector<Vec3>& nodes, std::vector<Tet>& elements);

}  // namespace fracture::sim
