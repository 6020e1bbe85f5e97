#pragma once
// Gap certificates: a candidate pair that the narrow phase found apart with room to
// spare stays apart until its nodes have travelled that room, so it needs no test until
// then. Most candidate pairs of a fragment contact are apart (97% on wall.yaml), and the
// candidate list is kept for many steps (it is valid while no node has moved a broad-phase
// margin), so most pairs skip most steps.
//
// Why it is exact (the skipped pair gives what the narrow phase would have given, bit for
// bit: no overlap, no force, its allowance 0):
//  - Motion. Displacements are counted from the positions the candidate list was built
//    at (TetContact's reference; valid while no node has moved a margin from it). A tet
//    whose four corners each moved at most d lies within d of where it was (a point of
//    it is the same convex combination of the moved corners). Between the certificate's
//    step n and a later step m a corner moved at most |x(m) - ref| + |x(n) - ref|, so
//    the element at most moved(m) + moved(n), moved its largest corner displacement
//    from the reference. When a plane separated A and B by g at n, it still separates
//    them by g - (moved_A(n) + moved_B(n)) - (moved_A(m) + moved_B(m)) at m.
//  - Snapping. intersectTets treats a vertex within eps = 1e-12 L of a plane as on it,
//    so it can find volume in a pair that is apart by less than the reach of that
//    snapping: the tet with its planes moved out by eps, within eps x snapInflation of
//    the tet (tet_intersection.hpp). Every vertex the clipping keeps or makes lies in A
//    and in B grown so; the containment tests ask A inside grown B, or B inside grown A.
//    If the room left exceeds eps (1 + inflation of A + inflation of B), no vertex
//    survives, nothing is contained, and the volume is exactly 0, as when a test
//    separates them. The pair's L is bounded from the certificate's: L now <=
//    L then + 2 (room used) < L then + 2 g. The bound takes twice eps for rounding (a few
//    ulp of L, a thousandth of eps).
//  - The displacements and the room round by about 1e-16 of their size; the bound takes
//    1e-9 of them.
//  - Paths. The reference bound above is loose for a pair whose nodes had already moved
//    far from the reference when it was certified: a fragment drifting towards the margin
//    leaves no room (measured on wall.yaml: of the pairs found apart with a positive gap,
//    78% had a gap below the displacement already counted, so no certificate). The
//    certificate therefore also counts each node's path, the sum of its displacements
//    between the contact's steps (NodePaths): P(m) - P(n) >= |x(m) - x(n)| by the
//    triangle inequality, so an element moved at most max P(m) - min P(n) over its
//    nodes between n and m, and the plane still separates the pair by g - that of A -
//    that of B. The pair is skipped when either bound leaves room. The sums round by
//    about 1e-16 of their size per step; NodePaths starts afresh after 1e6 steps, so
//    they stay within 1e-9 of their size (the bound's slack) and the certificates of
//    the old sums are dropped.
// A certificate holds for one reference: TetContact drops them all when the candidate
// list is rebuilt (new reference positions, and the paths start afresh), keeps them
// through local patches after a remesh (the reference and paths of the nodes kept are
// kept), and drops a pair's when either element's nodes change.
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "collide/tet_intersection.hpp"
#include "sim/body.hpp"

namespace fracture::collide {

/// Each node's path: the sum of its displacements between calls of update, m.
class NodePaths {
public:
  /// Adds each node's displacement since the last call (a node new since then starts at
  /// 0 where it is). Returns false when the paths started afresh (the first call, other
  /// bodies, fewer nodes, or 1e6 calls since the last start): certificates made on the
  /// old sums no longer hold.
  bool update(std::span<const sim::Body> bodies);
  void clear();
  /// [node] for body b, m; empty before the first update.
  const std::vector<double>& of(std::size_t b) const { return path_[b]; }
  std::size_t bodies() const { return path_.size(); }

private:
  std::vector<std::vector<sim::Vec3>> last_;  // [body][node] positions at the last call
  std::vector<std::vector<double>> path_;     // [body][node]
  long long calls_ = 0;                       // since the last start
};

/// What a pair's certificate needs of one element at the current positions.
struct ElementReach {
  /// Largest distance of its nodes from their reference positions, m (infinite for a
  /// node without one).
  double moved = std::numeric_limits<double>::infinity();
  double inflation = std::numeric_limits<double>::infinity();  ///< snapInflation of its tet
  /// Least and largest path of its nodes (NodePaths), m; infinite largest without paths.
  double pathLeast = 0;
  double pathMost = std::numeric_limits<double>::infinity();
};
/// `x` the nodes' positions now, `reference` where the candidate list was built, `path`
/// the nodes' paths (NodePaths::of; empty or short: no path bound).
ElementReach elementReach(const std::vector<sim::Vec3>& x, const std::vector<sim::Vec3>& reference,
                          const sim::Tet& nodes, const std::vector<double>& path = {});

/// A pair found apart by `gap` (m, separationGap) now; default: none (never apart).
struct GapCertificate {
  double threshold = -std::numeric_limits<double>::infinity();  ///< gap - moved of A - moved of B, m
  double pathThreshold = -std::numeric_limits<double>::infinity();  ///< gap + pathLeast of A and of B, m
  double snap = 0;  ///< 2 x 1e-12 x the bound on L (m): the snapping's eps, doubled for rounding
};

/// The certificate for a pair with room `gap` (m) and length scale `length` (m, the pair's
/// L: TetIntersection::length_scale) at the current positions; none when gap <= 0.
GapCertificate certify(double gap, double length, const ElementReach& a, const ElementReach& b);

/// True when the pair is still certainly apart at the positions `a` and `b` were taken at:
/// intersectTets finds it Separated or with zero volume.
inline bool stillApart(const GapCertificate& c, const ElementReach& a, const ElementReach& b) {
  const double travelled = a.moved + b.moved;
  const double room = c.threshold - travelled - 1e-9 * (std::abs(travelled) + std::abs(c.threshold));
  const double walked = a.pathMost + b.pathMost;
  const double pathRoom = c.pathThreshold - walked - 1e-9 * (std::abs(walked) + std::abs(c.pathThreshold));
  // Each comparison false for NaN or infinite inflation.
  const double needed = c.snap * (1.0 + a.inflation + b.inflation);
  return room > needed || pathRoom > needed;
}

}  // namespace fracture::collide
