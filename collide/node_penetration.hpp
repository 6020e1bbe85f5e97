#pragma once
// The node-penetration penalty, the paper's cheaper alternative to overlap volumes
// (O'Brien & Hodgins 1999, sec. 3.3; docs/method.md sec. 4): a node inside another body's
// tet is pushed out through the nearest face, and the reaction is spread over that tet's
// nodes so that net force and moment are the negation of the node's.
#include "collide/tet_geometry.hpp"

namespace fracture::collide {

/// Where a point sits relative to a tet.
struct NodePenetration {
  bool inside = false;  ///< strictly inside all four face planes
  double depth = 0.0;   ///< distance below the nearest considered face plane, m (0 if not inside)
  int face = -1;        ///< that face (the one opposite vertex `face`), -1 if not inside or none considered
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< that face's outward unit normal
  Eigen::Vector4d weights = Eigen::Vector4d::Zero(); ///< barycentric coordinates of the point in the tet
};

/// Classify `point` (world, m) against `tet` (world, m, either orientation). Only faces
/// whose bit is set in `face_mask` (bit f for face f) are candidates for the nearest face:
/// pass the faces on the body's surface so a node is not pushed through an interior face
/// into the next tet. For a point inside a convex tet the distance to its boundary is the
/// smallest distance to a face plane, so depth is exact when all faces are considered.
NodePenetration nodePenetration(const Eigen::Vector3d& point, const Tet& tet,
                                unsigned face_mask = 0b1111u);

// The force of a node contact is the contact law's nodePressure (collide/contact_law.hpp);
// the tet's nodes take -weights[i] times it (collide/tet_node_contact.cpp).

}  // namespace fracture::collide
