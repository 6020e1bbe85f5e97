#pragma once
// Overlap of a tetrahedron with a half-space, the ground-contact form of the overlap-volume
// penalty (O'Brien & Hodgins 1999, sec. 3.3): a closed-form clip, no polygons.
#include "collide/tet_geometry.hpp"

namespace fracture::collide {

/// Part of a tet inside the solid half-space H = {x : normal.x < offset}.
struct TetHalfSpaceOverlap {
  double volume = 0.0;                                  ///< |T n H|, m^3
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();   ///< centre of mass of T n H, world, m (tet's vertex mean when volume is 0)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();     ///< unit normal / |normal|: points out of H, the direction of the penalty force on the tet
  int vertices_inside = 0;                              ///< vertices with normal.x < offset (0..4)
  /// Area of the tet's section by the plane, m^2: dV/d(depth), the contact patch of a flat
  /// penalty (a triangle for 1 or 3 vertices inside, a quadrilateral for 2; 0 for 0 or 4).
  double cross_section = 0.0;
};

/// T n H for a tet (world points, m, either orientation) and the half-space
/// {x : normal.x < offset} (normal any nonzero length, offset in the same units times m).
/// With s_i the signed height of vertex i above the plane and t_ij = s_i / (s_i - s_j) the
/// edge parameter where it crosses (s_i < 0 <= s_j, so the denominator is at least |s_i|:
/// finite, in (0, 1]):
///   1 vertex i below: the corner tet (p_i, q_ij, q_ik, q_il), volume V t_ij t_ik t_il;
///   2 below (i, j): the prism (p_i, q_ik, q_il) - (p_j, q_jk, q_jl);
///   3 below (l above): the prism (p_i, p_j, p_k) - (q_il, q_jl, q_kl);
///   4 below: the whole tet.
/// Prisms are split into three tets, never computed as a difference, so a tet barely
/// above or barely below the plane loses no precision. The result is continuous as
/// vertices cross the plane, so no tolerance is needed. A zero `normal` gives no overlap.
TetHalfSpaceOverlap halfSpaceOverlap(const Tet& tet, const Eigen::Vector3d& normal, double offset);

}  // namespace fracture::collide
