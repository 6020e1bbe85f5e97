#pragma once
// Local remeshing at a failing node (docs/method.md section 6, paper sec. 4.3), by edge
// bisection then reassignment ("A way to implement it"):
//  1. classify every vertex of the node's elements by signed distance to the fracture
//     plane (world positions), snapping to the plane those closer than snapDistance, or
//     whose line from the node makes an angle below snapAngle with the plane (item 6);
//  2. bisect each edge of the node's elements whose endpoints lie strictly on opposite
//     sides where the plane crosses it, in order of the sorted node-id pair, every
//     element around that edge included (the mesh stays conforming); the new node's
//     material position, world position and velocity are interpolated linearly at the
//     crossing parameter, so the deformation field is unchanged;
//  3. duplicate the node into n+ (the old index) and n- (a new one) and hand each of its
//     elements to one side; a bisected edge whose surrounding elements all contained the
//     node lies on the surface, and its new node gets a twin on the n- side (item 5).
// Only touched elements get updateElement(), only their nodes get new masses; faces
// inherit the original-surface bit where they lie inside a parent's original face.
//
// One more guard than the paper's: a bisection that would leave a child element below
// minVolumeFraction of the element it came from snaps the edge's nearer endpoint
// instead (the paper's snapping thresholds alone do not bound sliver volumes).
#include <string>
#include <vector>

#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct RemeshSettings {
  double snapDistance = 5e-3;     // m, paper sec. 4.3
  double snapAngle = 0.1;         // rad, paper sec. 4.3
  // Smallest volume of a produced element relative to its pre-split parent (not in the
  // paper; 0 disables the guard, leaving only the two snapping thresholds). Slivers set
  // the stable time step: measured on a pulled bar, 0.01 let the automatic step fall
  // 1000-fold within a few dozen splits, 0.1 about 20-fold.
  double minVolumeFraction = 0.1;
};

struct NodeSplit {
  bool split = false;
  std::string reason;                   // why the node was not split, if it was not
  int32_t nodePlus = -1;                // the old node index, now on the + side
  int32_t nodeMinus = -1;               // its duplicate on the - side
  std::vector<int32_t> touchedElements; // elements created or changed, ascending
  std::vector<int32_t> parentElements;  // for each touched element, its pre-split element
  std::vector<int32_t> touchedNodes;    // nodes of touched elements (masses recomputed), ascending
  std::vector<int32_t> newNodes;        // edge nodes, n-, surface twins, ascending
  int bisections = 0;
  int snappedVertices = 0;             // vertices put onto the plane (thresholds or guard)
};

// Splits `node` along the plane through its world position with unit normal
// `planeNormal` (world frame). Leaves the mesh unchanged (split == false) when the
// plane does not separate the node's elements or the result would be degenerate.
NodeSplit splitNode(TetMesh& mesh, const Materials& material, int32_t node, const Vec3& planeNormal,
                    const RemeshSettings& settings = {});

// Elements incident to a node, ascending (from the incidence arrays).
std::vector<int32_t> elementsOfNode(const TetMesh& mesh, int32_t node);

}  // namespace fracture::sim
