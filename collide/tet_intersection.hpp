#pragma once
// Exact intersection of two tetrahedra by clipping (O'Brien & Hodgins 1999, sec. 3.3;
// docs/method.md sec. 4). Tet A, held as a polyhedron (vertex graph, every vertex of degree
// three, as in Powell & Abel's r3d, J. Comput. Phys. 2015), is clipped by B's four
// half-spaces. Each clip cuts A's faces Sutherland-Hodgman style and closes the hole
// with a cap on B's plane: the caps are exactly B's faces clipped against A, and the cut
// faces are A's faces clipped against B. Each new vertex is computed once and shared by
// every face through it, so the surface is closed by construction even when faces are
// nearly parallel. Clipping both tets' face lists separately would cut the two nearly
// coplanar sheets along lines that disagree by rounding / angle and leak volume through
// the gap; this was measured at up to 3e-5 relative for a tet against its copy turned by
// 1e-11 rad.
// The resulting polygons are tagged with the tet that contributed them. No heap allocation.
#include "collide/tet_geometry.hpp"

#include <array>
#include <cstdint>

namespace fracture::collide {

/// Snapping tolerance, relative to the pair's length scale L (largest bounding-box edge of
/// the two tets). Signed distances are evaluated in a frame local to the pair, where their
/// rounding error is a few ulp of L (about 1e-15 L); 1e-12 L is some 500 times that, so a
/// vertex that lies on a plane in exact arithmetic is classified "on" and never spawns a
/// sliver from rounding, while the volume error it can cause (below tolerance x surface
/// area, about 1e-12 L^3) stays far under anything a penalty force resolves.
inline constexpr double kContactRelativeTolerance = 1e-12;

/// Which tet's face a polygon of the intersection lies on.
enum class FaceSource : std::uint8_t { A, B };

/// A face of the intersection (a convex polyhedron with at most 8 faces) has at most 7
/// edges; the spare slots absorb the zero-length edges that snapped vertices can add.
inline constexpr int kMaxPolygonVertices = 16;
/// At most 8 faces in exact arithmetic; spare slots for the same reason.
inline constexpr int kMaxIntersectionPolygons = 16;

/// One face of the intersection polyhedron: a convex polygon whose vertices run
/// counter-clockwise seen from outside the polyhedron (so its Newell normal points
/// outward), in the local frame of TetIntersection.
struct IntersectionPolygon {
  std::array<Eigen::Vector3d, kMaxPolygonVertices> vertex;
  int count = 0;
  FaceSource source = FaceSource::A;
  int face = 0;  ///< index of the source tet's face (the face opposite that vertex)
};

/// How the two tets relate, found by the cheap tests before any clipping.
enum class TetRelation : std::uint8_t {
  Separated,  ///< boxes or a face plane separate them: the intersection has no volume
  AInsideB,   ///< every vertex of A lies in closed B: A n B = A
  BInsideA,   ///< every vertex of B lies in closed A: A n B = B
  Clipped,    ///< general case, polygons built by clipping
};

/// The intersection polyhedron. Vertices are stored relative to `origin` (world =
/// origin + local), a vertex of A, so sums over them keep the precision of the tets' size
/// rather than of their distance from the world origin.
struct TetIntersection {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< world position of the local frame, m
  double length_scale = 0.0;                         ///< L, m
  TetRelation relation = TetRelation::Separated;
  std::array<IntersectionPolygon, kMaxIntersectionPolygons> polygon;
  int count = 0;
  /// Set if a fixed-size buffer would have overflowed (never seen; the polygons are then
  /// incomplete and overlapMoments reports no overlap rather than a wrong one).
  bool overflow = false;
};

/// Intersect tets a and b (world points, m, either orientation). A vertex of A within
/// tolerance x L of one of B's planes counts as on it and is kept, so faces of A and B that
/// are coplanar with the same outward direction (a shared boundary plane, e.g. a tet
/// inside another touching its face) are contributed once, by A. A degenerate tet
/// (volume below tolerance x L^3) gives Separated.
TetIntersection intersectTets(const Tet& a, const Tet& b);

}  // namespace fracture::collide
