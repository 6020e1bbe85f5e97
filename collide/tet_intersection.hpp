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

inline constexpr std::int8_t kNotSeparated = -1;
inline constexpr std::int8_t kSeparatedByBoxes = 0;
inline constexpr std::int8_t kSeparatedByPlaneOfA = 1;  ///< + face, 1..4
inline constexpr std::int8_t kSeparatedByPlaneOfB = 5;  ///< + face, 5..8
/// + 6 i + j, 9..44: the axis across edge i of A and edge j of B (kTetEdges), beyond the
/// snapping's reach (edgeSeparation).
inline constexpr std::int8_t kSeparatedByEdges = 9;
inline constexpr std::int8_t kLastSeparation = kSeparatedByEdges + 35;

/// A tet's six edges as pairs of corners.
inline constexpr int kTetEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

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
  /// Which test found the tets Separated: kSeparatedByBoxes, kSeparatedByPlaneOfA + f or
  /// kSeparatedByPlaneOfB + f (the face plane opposite vertex f), kSeparatedByEdges + k
  /// (only when asked for, EdgeAxes::Try); kNotSeparated otherwise (a degenerate tet, or
  /// touching or overlapping).
  std::int8_t separation = -1;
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

/// What intersectTets computes of one tet alone: its world corners and box, and, for the
/// tet in the role of A, its corners in its own local frame (relative to corner 0, the
/// intersection's origin), six times its signed volume and its face planes in that
/// frame. A contact step that meets each element in many pairs computes this once per
/// element instead of once per pair; the results are the same bits (the same operations
/// on the same numbers).
struct PreparedTet {
  Tet world;
  Eigen::Vector3d lo, hi;  ///< world bounding box, m
  Tet local;               ///< world - world[0], m
  double vol6 = 0;         ///< sixSignedVolume(local), m^3
  TetPlanes planes;        ///< tetPlanes(local, vol6 > 0)
};
PreparedTet prepareTet(const Tet& world);

/// True when the pair's bounding boxes overlap by no more than tolerance x L on some axis:
/// intersectTets then returns Separated at its first test (this is that test).
bool boxesApart(const PreparedTet& a, const PreparedTet& b);

/// True when test `separation` (a TetIntersection::separation, kSeparatedByBoxes to
/// kLastSeparation) separates a and b, computed as intersectTets computes it: then
/// intersectTets(a, b) is Separated (a box or face test), or has no volume (an edge axis:
/// edgeSeparation). False for kNotSeparated. A contact step first tries the test that
/// separated the pair on the step before: pairs that stay apart mostly stay apart by the
/// same plane, and one plane costs a sixteenth of all eight.
bool separatedBy(const PreparedTet& a, const PreparedTet& b, int separation);

/// The room test `separation` (as in separatedBy) finds between a and b, m: along the
/// box axes (kSeparatedByBoxes: the widest of the three box gaps) or along the unit
/// normal of the face plane or edge axis, how far the nearest vertex of the far tet lies
/// beyond the farthest vertex of the near one. Positive: that plane separates the closed
/// tets by this much (up to rounding, a few ulp of the pair's size); zero or negative: the
/// test does not separate them. kNotSeparated gives -infinity.
double separationGap(const PreparedTet& a, const PreparedTet& b, int separation);

/// The first of the 36 edge-edge axes (A's edge i x B's edge j, kTetEdges) along which a
/// and b lie apart by more than twice the snapping's reach, 2 eps (1 + snapInflation(a)
/// + snapInflation(b)), eps = kContactRelativeTolerance L: kSeparatedByEdges + 6 i + j,
/// or kNotSeparated. Face planes and boxes do not separate every pair of disjoint tets;
/// these axes complete the separating-axis test. Beyond that reach no vertex of
/// intersectTets's clip survives (every vertex it keeps or makes lies in A and in B with
/// its planes moved out by eps, which lies within eps snapInflation(B) of B; the same
/// argument as the gap certificates', collide/gap_certificate.hpp) and neither tet lies
/// in the other, so intersectTets finds no volume; measured on wall.yaml, 98% of the
/// pairs whose clip found nothing were apart along an edge axis by more than 1e-6 of
/// their size, most by more than 1e-3.
std::int8_t edgeSeparation(const PreparedTet& a, const PreparedTet& b);

/// How far intersectTets's snapping can reach out of a tet: moving all four face planes
/// of t out by eps (a vertex within eps of a plane counts as inside it) gives the tet
/// scaled about its incentre by (r + eps) / r, r the inradius, which lies within
/// eps x (longest edge / r) of t. This returns a bound on longest edge / r from the box
/// and the volume alone (longest edge <= sqrt(3) box extent, total face area <= sqrt(3)
/// (longest edge)^2, r = 3 volume / area): 18 extent^3 / |vol6|, rounded up to 20.
/// Infinite for a flat tet.
double snapInflation(const PreparedTet& t);
/// The same of a tet's world corners, without preparing the rest (the same bits as
/// snapInflation(prepareTet(world))).
double snapInflation(const Tet& world);

/// Whether intersectTets tries the edge axes (edgeSeparation) before it clips.
enum class EdgeAxes : std::uint8_t { Skip, Try };

/// intersectTets(a.world, b.world), bit for bit (intersectTets is this with both prepared
/// on the spot). A's planes are tried before B's: which plane separates does not change
/// the result, and A's cost nothing here while B's must be built in A's frame. With
/// EdgeAxes::Try a pair that no box or face test separates but an edge axis does
/// (edgeSeparation) is Separated too: where intersectTets would have clipped it to no
/// volume. Worth it for pairs likely apart (the 36 axes cost about one clip).
TetIntersection intersectTets(const PreparedTet& a, const PreparedTet& b, EdgeAxes edges = EdgeAxes::Skip);

}  // namespace fracture::collide
