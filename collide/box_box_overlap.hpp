#pragma once
// The overlap of two boxes, for a box obstacle against a box obstacle
// (obstacle_contact.hpp), as the hydrostatic potential of one box's depth field:
// psi = integral over A n B of phi_B(x), phi_B the distance from x to B's surface. Inside
// a box phi is the distance to the nearest face's plane, so B splits into six frustums
// R_f (the points nearest to face f; half-sizes h_j - h_i + t at height t along the
// face's axis i) on each of which phi = h_i - t is linear; each frustum and A are cut
// into their six Kuhn tets (kuhn_tets.hpp), so the 6 x 36 tet-tet intersections
// (tet_intersection.hpp) partition A n B: their volumes and centroids give V, the
// centroid and psi exactly. Moving A moves only A's faces through the fixed field, so
//   dpsi/dx_A = integral over A's surface inside B of phi N dA,
//   dpsi/dtheta_A = integral of phi (x - c_A) x N dA,
// over the intersection polygons on A's faces (the cuts between A's tets cancel and are
// left out), exact by the triangle centroid (phi linear) and edge-midpoint (quadratic)
// rules. Against a face of B this is the box-plane potential: a box resting on a box
// is pushed by the pressure k phi, which also rights it when it tilts. The field is the
// box with the larger smallest half extent (the deeper field; B on a tie).
#include "collide/contact_law.hpp"
#include "collide/rigid_motion.hpp"

namespace fracture::collide {

/// psi and its gradient for boxes of those poses and half extents: side 0 is A, side 1 is
/// B, whichever gives the field. Empty (volume 0, zero gradients) when apart or touching.
RigidFieldOverlap boxBoxOverlap(const RigidPose& a, const Vec3& half_a, const RigidPose& b, const Vec3& half_b);

}  // namespace fracture::collide
