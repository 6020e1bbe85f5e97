#include "collide/tet_intersection.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace fracture::collide {
namespace {

using Vec3 = Eigen::Vector3d;

// A convex polyhedron as a graph in which every vertex has exactly three neighbours,
// listed in a consistent rotational order (r3d's convention: clockwise seen from
// outside). corner[v][k] names the face between the edges to neighbour k and neighbour
// k + 1 of v: 0..3 for A's faces, 4..7 for B's (4 + plane index). Walking a face: arrive
// at v from neighbour k, leave to neighbour k + 1.
//
// A clip marks the vertices it removes dead and appends the new ones; it does not
// renumber the rest (a compaction after every plane, dropping the dead and renumbering,
// cost about a fifth of the clip). Nothing depends on the numbers themselves, only on the
// order of the live vertices, which a compaction keeps: the clip visits them in index
// order, new vertices follow the old ones, and extractFaces starts its faces in index
// order. So the polygons are the same, vertex for vertex, as with compaction.
constexpr int kMaxLive = 48;  // live vertices at once, old and new (a simple polyhedron
                              // with 8 faces has 12; a clip holds old and new ones at
                              // once, plus snapped duplicates): beyond, the clip overflows
constexpr int kMaxVertices = 2 * kMaxLive;  // live and dead; compacted when over kMaxLive
struct ClipPolyhedron {
  std::array<Vec3, kMaxVertices> pos;
  std::array<std::array<std::int8_t, 3>, kMaxVertices> neighbour;
  std::array<std::array<std::int8_t, 3>, kMaxVertices> corner;
  std::array<bool, kMaxVertices> dead;
  int count = 0;  // slots used, live and dead
  int live = 0;
};

int slotOf(const ClipPolyhedron& p, int v, int target) {
  const auto& n = p.neighbour[v];
  return n[0] == target ? 0 : (n[1] == target ? 1 : 2);
}

void initTet(ClipPolyhedron& p, const Tet& tet, bool positive) {
  // r3d's connectivity is for a positively oriented tet; swap two vertices otherwise.
  const std::array<int, 4> original = positive ? std::array<int, 4>{0, 1, 2, 3} : std::array<int, 4>{0, 2, 1, 3};
  static constexpr std::int8_t kNeighbour[4][3] = {{1, 3, 2}, {2, 3, 0}, {0, 3, 1}, {1, 2, 0}};
  p.count = p.live = 4;
  for (int v = 0; v < 4; ++v) {
    p.pos[v] = tet[original[v]];
    p.dead[v] = false;
    for (int k = 0; k < 3; ++k) {
      p.neighbour[v][k] = kNeighbour[v][k];
      // The corner spans v, neighbour k and neighbour k + 1: the face opposite the fourth
      // vertex, labelled by that vertex's index in the caller's tet.
      const int missing = 6 - v - kNeighbour[v][k] - kNeighbour[v][(k + 1) % 3];
      p.corner[v][k] = static_cast<std::int8_t>(original[missing]);
    }
  }
}

// Drops the dead vertices and renumbers the live ones in their order (what every clip
// did before; here only when the slots run short).
void compact(ClipPolyhedron& p) {
  std::array<std::int8_t, kMaxVertices> index;
  int kept = 0;
  for (int v = 0; v < p.count; ++v) {
    if (p.dead[v]) continue;
    index[v] = static_cast<std::int8_t>(kept);
    p.pos[kept] = p.pos[v];
    p.neighbour[kept] = p.neighbour[v];
    p.corner[kept] = p.corner[v];
    p.dead[kept] = false;
    ++kept;
  }
  p.count = p.live = kept;
  for (int v = 0; v < kept; ++v)
    for (int k = 0; k < 3; ++k) p.neighbour[v][k] = index[p.neighbour[v][k]];
}

// Clip by the half-space {x : normal.x <= offset}; the cap is labelled `cap`. A vertex
// within eps of the plane counts as inside (distance clamped to zero), so a face lying on
// the plane stays whole and no cap of zero area is made for it. New vertices sit where an
// edge from a kept vertex (s >= 0) to a removed one (s < -eps) crosses, at the weighted
// average (s_in x_out - s_out x_in) / (s_in - s_out): denominator above eps, weights in
// [0, 1), never NaN. Returns false if nothing is left or a buffer would overflow.
bool clipByPlane(ClipPolyhedron& p, const Vec3& normal, double offset, double eps, std::int8_t cap,
                 bool& overflow) {
  if (p.count > kMaxLive) compact(p);  // room for kMaxLive new slots
  std::array<double, kMaxVertices> s;  // distance inside the plane, >= 0 kept
  std::array<bool, kMaxVertices> removed;
  int n_removed = 0;
  for (int v = 0; v < p.count; ++v) {
    if (p.dead[v]) {
      removed[v] = false;  // not visited: no live vertex links to a dead one
      continue;
    }
    const double d = offset - normal.dot(p.pos[v]);
    removed[v] = d < -eps;
    s[v] = removed[v] ? d : std::max(d, 0.0);
    n_removed += removed[v];
  }
  if (n_removed == 0) return true;
  if (n_removed == p.live) {
    p.count = p.live = 0;
    return false;
  }
  const int old_count = p.count;
  int made = 0;
  for (int v = 0; v < old_count; ++v) {
    if (p.dead[v] || removed[v]) continue;
    for (int k = 0; k < 3; ++k) {
      const int u = p.neighbour[v][k];
      if (!removed[u]) continue;
      if (p.live + made == kMaxLive) {
        overflow = true;
        p.count = p.live = 0;
        return false;
      }
      const int w = p.count++;
      ++made;
      p.pos[w] = (s[v] * p.pos[u] - s[u] * p.pos[v]) / (s[v] - s[u]);
      p.dead[w] = false;
      // Edge v-u is cut at w: w keeps the two faces of that edge and gains the cap.
      p.neighbour[w][0] = static_cast<std::int8_t>(v);
      p.corner[w][0] = p.corner[v][(k + 2) % 3];
      p.corner[w][1] = cap;
      p.corner[w][2] = p.corner[v][k];
      p.neighbour[v][k] = static_cast<std::int8_t>(w);
    }
  }
  // Link the new vertices around the cap: from each, walk its face (corner 2) through
  // kept vertices to the next new vertex.
  for (int start = old_count; start < p.count; ++start) {
    int prev = start, cur = p.neighbour[start][0];
    int guard = 0;
    while (cur < old_count) {
      const int next = p.neighbour[cur][(slotOf(p, cur, prev) + 1) % 3];
      prev = cur;
      cur = next;
      if (++guard > kMaxLive) {
        overflow = true;
        p.count = p.live = 0;
        return false;
      }
    }
    p.neighbour[start][2] = static_cast<std::int8_t>(cur);
    p.neighbour[cur][1] = static_cast<std::int8_t>(start);
  }
  for (int v = 0; v < old_count; ++v) p.dead[v] = p.dead[v] || removed[v];
  p.live += made - n_removed;
  return true;
}

// Walk every face once and store it counter-clockwise seen from outside (the walk runs
// clockwise, so the vertices are stored in reverse).
void extractFaces(const ClipPolyhedron& p, TetIntersection& result) {
  std::array<std::array<bool, 3>, kMaxVertices> visited{};
  for (int v0 = 0; v0 < p.count; ++v0) {
    if (p.dead[v0]) continue;
    for (int k0 = 0; k0 < 3; ++k0) {
      if (visited[v0][k0]) continue;
      if (result.count == kMaxIntersectionPolygons) {
        result.overflow = true;
        return;
      }
      IntersectionPolygon& poly = result.polygon[result.count];
      std::array<int, kMaxPolygonVertices> walk;
      int n = 0, v = v0, k = k0;
      do {
        visited[v][k] = true;
        if (n == kMaxPolygonVertices) {
          result.overflow = true;
          return;
        }
        walk[n++] = v;
        const int next = p.neighbour[v][(k + 1) % 3];
        k = slotOf(p, next, v);
        v = next;
      } while (v != v0 || k != k0);
      if (n < 3) continue;
      for (int i = 0; i < n; ++i) poly.vertex[i] = p.pos[walk[n - 1 - i]];
      poly.count = n;
      const int label = p.corner[v0][k0];
      poly.source = label < 4 ? FaceSource::A : FaceSource::B;
      poly.face = label & 3;
      ++result.count;
    }
  }
}

void appendWholeTet(const Tet& tet, bool positive, FaceSource source, TetIntersection& result) {
  for (int f = 0; f < 4; ++f) {
    const auto fv = outwardFace(f, positive);
    IntersectionPolygon& out = result.polygon[result.count++];
    out.count = 3;
    for (int k = 0; k < 3; ++k) out.vertex[k] = tet[fv[k]];
    out.source = source;
    out.face = f;
  }
}

// The box of prepareTet (all that B's role needs).
PreparedTet boxOnly(const Tet& world) {
  PreparedTet t;
  t.world = world;
  t.lo = world[0];
  t.hi = world[0];
  for (int i = 1; i < 4; ++i) {
    t.lo = t.lo.cwiseMin(world[i]);
    t.hi = t.hi.cwiseMax(world[i]);
  }
  return t;
}

// The rest of prepareTet (A's role).
void addOwnFrame(PreparedTet& t) {
  for (int i = 0; i < 4; ++i) t.local[i] = t.world[i] - t.world[0];
  t.vol6 = sixSignedVolume(t.local);
  t.planes = tetPlanes(t.local, t.vol6 > 0.0);
}

// The pair's length scale L: the largest edge of the box around both.
double pairLength(const PreparedTet& a, const PreparedTet& b) {
  return (a.hi.cwiseMax(b.hi) - a.lo.cwiseMin(b.lo)).maxCoeff();
}

}  // namespace

PreparedTet prepareTet(const Tet& world) {
  PreparedTet t = boxOnly(world);
  addOwnFrame(t);
  return t;
}

bool boxesApart(const PreparedTet& a, const PreparedTet& b) {
  const double eps = kContactRelativeTolerance * pairLength(a, b);
  const Vec3 box_overlap = a.hi.cwiseMin(b.hi) - a.lo.cwiseMax(b.lo);
  return !(box_overlap.minCoeff() > eps);  // also catches NaN input
}

TetIntersection intersectTets(const Tet& a_world, const Tet& b_world) {
  PreparedTet a = boxOnly(a_world);
  const PreparedTet b = boxOnly(b_world);
  if (!boxesApart(a, b)) addOwnFrame(a);  // apart: the call below stops at the boxes
  return intersectTets(a, b);
}

namespace {

// The distances of plane (normal, offset) of one tet to the four vertices of the other,
// in A's frame: the other tet lies outside when every one is >= -eps.
bool allOutside(const Eigen::Vector3d& normal, double offset, const Tet& other, double eps) {
  bool outside = true;
  for (int i = 0; i < 4; ++i) outside &= normal.dot(other[i]) - offset >= -eps;
  return outside;
}

// B's corners in A's frame (origin A's corner 0).
Tet inFrameOf(const PreparedTet& a, const PreparedTet& b) {
  Tet local;
  for (int i = 0; i < 4; ++i) local[i] = b.world[i] - a.world[0];
  return local;
}

// Edge axis k (A's edge k / 6 across B's edge k % 6), unnormalised, and the gap along
// it times its length: the larger of the two orders of the tets' projections.
double scaledEdgeGap(const Tet& a, const Tet& b, int k, Vec3& axis) {
  const int i = k / 6, j = k % 6;
  axis = (a[kTetEdges[i][1]] - a[kTetEdges[i][0]]).cross(b[kTetEdges[j][1]] - b[kTetEdges[j][0]]);
  double a_lo = axis.dot(a[0]), a_hi = a_lo, b_lo = axis.dot(b[0]), b_hi = b_lo;
  for (int v = 1; v < 4; ++v) {
    const double pa = axis.dot(a[v]), pb = axis.dot(b[v]);
    a_lo = std::min(a_lo, pa);
    a_hi = std::max(a_hi, pa);
    b_lo = std::min(b_lo, pb);
    b_hi = std::max(b_hi, pb);
  }
  return std::max(b_lo - a_hi, a_lo - b_hi);
}

// Twice the snapping's reach (edgeSeparation), m.
double edgeReach(const PreparedTet& a, const PreparedTet& b, double eps) {
  return 2 * eps * (1 + snapInflation(a) + snapInflation(b));
}

// Apart along the axis by more than `reach` (both sides squared: no square root; false
// for a zero axis, NaN or infinite reach).
bool apartBeyond(double scaled_gap, const Vec3& axis, double reach) {
  return scaled_gap > 0 && scaled_gap * scaled_gap > reach * reach * axis.squaredNorm();
}

// edgeSeparation with A's frame and eps already at hand.
std::int8_t edgeSeparationIn(const Tet& a, const Tet& b, double reach) {
  if (!(reach < std::numeric_limits<double>::infinity())) return kNotSeparated;  // a flat tet
  Vec3 axis;
  for (int k = 0; k < 36; ++k)
    if (apartBeyond(scaledEdgeGap(a, b, k, axis), axis, reach)) return static_cast<std::int8_t>(kSeparatedByEdges + k);
  return kNotSeparated;
}

}  // namespace

std::int8_t edgeSeparation(const PreparedTet& a, const PreparedTet& b) {
  const double eps = kContactRelativeTolerance * pairLength(a, b);
  return edgeSeparationIn(a.local, inFrameOf(a, b), edgeReach(a, b, eps));
}

bool separatedBy(const PreparedTet& a, const PreparedTet& b, int separation) {
  if (separation == kSeparatedByBoxes) return boxesApart(a, b);
  if (separation < kSeparatedByBoxes || separation > kLastSeparation) return false;
  const double eps = kContactRelativeTolerance * pairLength(a, b);
  const Tet b_local = inFrameOf(a, b);
  if (separation >= kSeparatedByEdges) {
    Vec3 axis;
    const double gap = scaledEdgeGap(a.local, b_local, separation - kSeparatedByEdges, axis);
    return apartBeyond(gap, axis, edgeReach(a, b, eps));
  }
  if (separation < kSeparatedByPlaneOfB) {
    const int f = separation - kSeparatedByPlaneOfA;
    return allOutside(a.planes.normal[f], a.planes.offset[f], b_local, eps);
  }
  Eigen::Vector3d normal;
  double offset;
  tetPlane(b_local, separation - kSeparatedByPlaneOfB, sixSignedVolume(b_local) > 0.0, normal, offset);
  return allOutside(normal, offset, a.local, eps);
}

double separationGap(const PreparedTet& a, const PreparedTet& b, int separation) {
  if (separation == kSeparatedByBoxes) {
    const Vec3 gap = (b.lo - a.hi).cwiseMax(a.lo - b.hi);
    return gap.maxCoeff();
  }
  if (separation < kSeparatedByBoxes || separation > kLastSeparation)
    return -std::numeric_limits<double>::infinity();
  const Tet b_local = inFrameOf(a, b);
  if (separation >= kSeparatedByEdges) {
    Vec3 axis;
    const double scaled = scaledEdgeGap(a.local, b_local, separation - kSeparatedByEdges, axis);
    const double length = axis.norm();
    return length > 0 ? scaled / length : -std::numeric_limits<double>::infinity();
  }
  Vec3 normal;
  double offset;
  const Tet* near = &a.local;
  const Tet* far = &b_local;
  if (separation < kSeparatedByPlaneOfB) {
    normal = a.planes.normal[separation - kSeparatedByPlaneOfA];
    offset = a.planes.offset[separation - kSeparatedByPlaneOfA];
  } else {
    tetPlane(b_local, separation - kSeparatedByPlaneOfB, sixSignedVolume(b_local) > 0.0, normal, offset);
    std::swap(near, far);
  }
  if (normal.squaredNorm() == 0) return -std::numeric_limits<double>::infinity();  // a flat face
  double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
  for (int i = 0; i < 4; ++i) {
    nearest = std::min(nearest, normal.dot((*far)[i]) - offset);
    farthest = std::max(farthest, normal.dot((*near)[i]) - offset);
  }
  return nearest - farthest;
}

double snapInflation(const PreparedTet& t) {
  const double extent = (t.hi - t.lo).maxCoeff();
  const double flatness = std::abs(t.vol6);
  if (!(flatness > 0)) return std::numeric_limits<double>::infinity();
  return 20.0 * extent * extent * extent / flatness;
}

double snapInflation(const Tet& world) {
  // boxOnly's box and addOwnFrame's volume without the rest of a PreparedTet (this runs
  // for every element of the list at every step: gap certificates).
  Vec3 lo = world[0], hi = world[0];
  for (int i = 1; i < 4; ++i) {
    lo = lo.cwiseMin(world[i]);
    hi = hi.cwiseMax(world[i]);
  }
  Tet local;
  for (int i = 0; i < 4; ++i) local[i] = world[i] - world[0];
  const double extent = (hi - lo).maxCoeff();
  const double flatness = std::abs(sixSignedVolume(local));
  if (!(flatness > 0)) return std::numeric_limits<double>::infinity();
  return 20.0 * extent * extent * extent / flatness;
}

TetIntersection intersectTets(const PreparedTet& pa, const PreparedTet& pb, EdgeAxes edges) {
  TetIntersection result;
  result.origin = pa.world[0];

  // Bounding boxes first: the cheapest rejection.
  const double length = pairLength(pa, pb);
  result.length_scale = length;
  const double eps = kContactRelativeTolerance * length;
  if (boxesApart(pa, pb)) {
    result.separation = kSeparatedByBoxes;
    return result;
  }

  // Every early return below gives the same Separated result, so the tests run
  // cheapest first: A's (prepared) degeneracy and planes, then B's, which must be
  // built in A's frame.
  const Tet& a = pa.local;
  const Tet b = inFrameOf(pa, pb);
  const double vol6_a = pa.vol6;
  const double degenerate = kContactRelativeTolerance * length * length * length;
  if (std::abs(vol6_a) <= degenerate) return result;
  // Face-normal separating axes; the same distances find containment.
  const TetPlanes& planes_a = pa.planes;
  bool a_inside_b = true, b_inside_a = true;
  for (int j = 0; j < 4; ++j) {
    bool b_outside = true;
    for (int i = 0; i < 4; ++i) {
      const double d = planes_a.signedDistance(j, b[i]);
      b_outside &= d >= -eps;
      b_inside_a &= d <= eps;
    }
    if (b_outside) {
      result.separation = static_cast<std::int8_t>(kSeparatedByPlaneOfA + j);
      return result;
    }
  }
  const double vol6_b = sixSignedVolume(b);
  if (std::abs(vol6_b) <= degenerate) return result;
  const TetPlanes planes_b = tetPlanes(b, vol6_b > 0.0);
  for (int j = 0; j < 4; ++j) {
    bool a_outside = true;
    for (int i = 0; i < 4; ++i) {
      const double d = planes_b.signedDistance(j, a[i]);
      a_outside &= d >= -eps;
      a_inside_b &= d <= eps;
    }
    if (a_outside) {
      result.separation = static_cast<std::int8_t>(kSeparatedByPlaneOfB + j);
      return result;
    }
  }

  const bool positive_a = vol6_a > 0.0, positive_b = vol6_b > 0.0;
  if (a_inside_b) {
    result.relation = TetRelation::AInsideB;
    appendWholeTet(a, positive_a, FaceSource::A, result);
  } else if (b_inside_a) {
    result.relation = TetRelation::BInsideA;
    appendWholeTet(b, positive_b, FaceSource::B, result);
  } else {
    if (edges == EdgeAxes::Try) {
      const std::int8_t edge = edgeSeparationIn(a, b, edgeReach(pa, pb, eps));
      if (edge != kNotSeparated) {
        result.separation = edge;
        return result;
      }
    }
    result.relation = TetRelation::Clipped;
    ClipPolyhedron p;
    initTet(p, a, positive_a);
    bool alive = true;
    for (int j = 0; j < 4 && alive; ++j) {
      alive = clipByPlane(p, planes_b.normal[j], planes_b.offset[j], eps, static_cast<std::int8_t>(4 + j),
                          result.overflow);
    }
    if (alive) extractFaces(p, result);
  }
  return result;
}

}  // namespace fracture::collide
