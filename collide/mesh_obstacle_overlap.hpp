#pragma once
// A dynamic sphere or box against a triangle-mesh obstacle (static or scripted;
// obstacle_contact.hpp), by the signed distance sd of the mesh's closed surface
// (triangle_mesh_distance.hpp). Its gradient is the unit vector n = (y - q) / sd from
// the nearest surface point q wherever q is unique (faces, and outside convex edges and
// corners); there the loads below are the exact gradient of their energy. Where two
// surface points are equally near (inside a concave crease, on the medial axis) the
// nearest switches and the force jumps: not conservative there.
//  - Sphere: the cap of the sphere beyond the tangent plane at q, depth r - sd(c), as
//    sphere against a plane: E = k psi(r - sd), force k V n through q and the centre.
//  - Box: each corner below the surface, depth d = -sd, is a spring k d along n at the
//    corner, E = k d^2 / 2, as an overlap of "volume" d (m), psi = d^2 / 2 and section 1,
//    so the rigid law applies unchanged. Only corners are tested: a mesh ridge or peak
//    pressed into a box face or edge between its corners is not felt.
// Nothing is found deeper than the distance's reach (the sphere's radius, the box's
// smallest half extent: ObstacleContact sets it): far beyond any sink the stiffness allows.
#include <array>

#include "collide/contact_law.hpp"
#include "collide/rigid_motion.hpp"
#include "collide/triangle_mesh_distance.hpp"

namespace fracture::collide {

/// The sphere pushed along the surface's outward gradient; empty when clear or out of reach.
RigidOverlap sphereMeshOverlap(const Vec3& centre, double radius, const RigidPose& mesh,
                               const TriangleMeshDistance& distance);

/// The box's eight corners, each an overlap as above (volume 0 for a corner outside).
std::array<RigidOverlap, 8> boxMeshCorners(const RigidPose& box, const Vec3& half_extents, const RigidPose& mesh,
                                           const TriangleMeshDistance& distance);

}  // namespace fracture::collide
