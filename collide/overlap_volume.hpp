#pragma once
// Overlap volume of two tetrahedra and the moments the penalty force needs
// (O'Brien & Hodgins 1999, sec. 3.3; docs/method.md sec. 4).
#include "collide/tet_intersection.hpp"

namespace fracture::collide {

/// Volume below which an intersection counts as empty, relative to L^3 (L the pair's
/// largest bounding-box edge). Touching configurations that no face plane separates (edge
/// on edge, vertex on face, the shared diagonal of a cube's Kuhn tets) reach the clipping
/// and leave rounding-sized polyhedra: at most 1.6e-18 L^3 over 36,000 randomly rotated
/// cases. 1e-13 L^3 is five orders above that, and small enough that dropping a genuine
/// sliver changes a sum of overlaps by less than 1e-12 L^3 (the partition test).
inline constexpr double kOverlapRelativeVolumeTolerance = 1e-13;

/// Moments of the intersection polyhedron P = A n B.
///
/// area_normal_a = sum over the faces of P that lie on A's boundary of (area x unit normal
/// pointing out of P), m^2; area_normal_b likewise for B's faces. P is closed, so by the
/// divergence theorem area_normal_a = -area_normal_b (up to rounding, see the tests).
///
/// Direction convention: A's faces of P are the part of A's surface inside B, and their
/// outward normals point deeper into B (A pokes into B through them). The penalty force on
/// A must push A back out of B, so it points along -area_normal_a (= +area_normal_b); the
/// force on B points along +area_normal_a. separatingDirection() returns that unit vector
/// for A.
///
/// When volume is zero (disjoint, touching, degenerate) every field is zero except
/// centroid, which is then the midpoint of the two vertex means (finite, never used by a
/// zero force). When one tet lies wholly inside the other, both area normals are exactly
/// zero: the overlap-volume method gives no direction there (see separatingDirection).
struct TetOverlap {
  double volume = 0.0;                                        ///< |A n B|, m^3
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();         ///< centre of mass of A n B, world, m
  Eigen::Vector3d area_normal_a = Eigen::Vector3d::Zero();    ///< m^2
  Eigen::Vector3d area_normal_b = Eigen::Vector3d::Zero();    ///< m^2
  double surface_area = 0.0;                                  ///< total area of P's faces, m^2
  TetRelation relation = TetRelation::Separated;
};

/// Exact overlap of tets a and b (world points, m, either orientation). Never NaN for
/// finite input; symmetric up to rounding: overlapVolume(b, a) has the same volume and
/// centroid and swapped area normals.
TetOverlap overlapVolume(const Tet& a, const Tet& b);

/// The same moments from an already built polyhedron (lets a caller inspect the
/// polygons and still get the numbers; overlapVolume is intersectTets + this).
TetOverlap overlapMoments(const TetIntersection& intersection, const Tet& a, const Tet& b);

/// Unit direction of the penalty force on A: the normalized (area_normal_b -
/// area_normal_a) / 2 (the two halves agree by the divergence theorem; averaging them
/// cancels part of the rounding and makes the direction exactly antisymmetric in the
/// arguments). If that vector is shorter than 1e-9 of the polyhedron's surface area,
/// which happens when one tet is (nearly) inside the other, the normals carry no
/// direction and the fallback is the unit vector from B's vertex mean to A's; if those
/// coincide too, the zero vector (no force). Zero for zero volume.
Eigen::Vector3d separatingDirection(const TetOverlap& overlap, const Tet& a, const Tet& b);

/// The area-weighted normal 0.5 (N_b - N_a) (m^2, the direction of the penalty on A)
/// taken over only those polygons of the intersection that lie on A's faces in `mask_a` or
/// B's faces in `mask_b` (bit f: the face opposite vertex f). Passing the faces on the
/// bodies' surfaces gives the contact normal of the two surfaces: the faces between
/// neighbouring elements of one mesh tilt a single pair's direction (their contributions
/// cancel only in the sum over neighbouring pairs), so a penalty k V n with n from all
/// faces would depend on how the bodies are tessellated. A polygon on a face of A in mask_a
/// that lies in the plane of a face of B in mask_b with the same outward normal (flush
/// side faces of two bodies) is left out: it is surface of both, and the two
/// contributions, equal and opposite, cancel (the clip keeps such a polygon once, as A's).
Eigen::Vector3d surfaceAreaNormal(const TetIntersection& intersection, const Tet& b, unsigned mask_a,
                                  unsigned mask_b);

}  // namespace fracture::collide
