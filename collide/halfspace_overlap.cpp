#include "collide/halfspace_overlap.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace fracture::collide {
namespace {

using Vec3 = Eigen::Vector3d;

// Accumulates signed tets: 6 x volume and 6 x volume x 4 x centroid.
struct TetSum {
  double six_volume = 0.0;
  Vec3 moment = Vec3::Zero();
  void add(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& p3) {
    const double v = (p1 - p0).dot((p2 - p0).cross(p3 - p0));
    six_volume += v;
    moment += v * (p0 + p1 + p2 + p3);
  }
  // Prism with ends (a0, a1, a2) and (b0, b1, b2), a_m joined to b_m; the three tets
  // share the quad diagonals a1-b0, a2-b1, a2-b0 and so tile a convex prism.
  void addPrism(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                const Vec3& b2) {
    add(a0, a1, a2, b0);
    add(a1, a2, b0, b1);
    add(a2, b0, b1, b2);
  }
};

}  // namespace

TetHalfSpaceOverlap halfSpaceOverlap(const Tet& tet, const Eigen::Vector3d& normal, double offset) {
  TetHalfSpaceOverlap result;
  result.centroid = vertexMean(tet);
  const double length = normal.norm();
  if (!(length > 0.0)) return result;
  result.normal = normal / length;

  // Local frame at vertex 0 keeps the sums at the precision of the tet's size.
  const Vec3 origin = tet[0];
  std::array<Vec3, 4> p;
  std::array<double, 4> s;
  std::array<int, 4> below{}, above{};
  int n_below = 0, n_above = 0;
  for (int i = 0; i < 4; ++i) {
    p[i] = tet[i] - origin;
    s[i] = (normal.dot(tet[i]) - offset) / length;
    if (s[i] < 0.0) {
      below[n_below++] = i;
    } else {
      above[n_above++] = i;
    }
  }
  result.vertices_inside = n_below;
  if (n_below == 0) return result;
  const auto cross = [&](int i, int j) {  // where edge i-j meets the plane; s_i < 0 <= s_j
    return Vec3(p[i] + (s[i] / (s[i] - s[j])) * (p[j] - p[i]));
  };

  TetSum sum;
  switch (n_below) {
    case 1: {
      const int i = below[0];
      const Vec3 q0 = cross(i, above[0]), q1 = cross(i, above[1]), q2 = cross(i, above[2]);
      sum.add(p[i], q0, q1, q2);
      result.cross_section = 0.5 * (q1 - q0).cross(q2 - q0).norm();
      break;
    }
    case 2: {
      const int i = below[0], j = below[1], k = above[0], l = above[1];
      const Vec3 qik = cross(i, k), qil = cross(i, l), qjk = cross(j, k), qjl = cross(j, l);
      sum.addPrism(p[i], qik, qil, p[j], qjk, qjl);
      // The section is the planar quadrilateral qik, qil, qjl, qjk (consecutive vertices
      // share a tet vertex); its area is half the cross product of its diagonals.
      result.cross_section = 0.5 * (qjl - qik).cross(qjk - qil).norm();
      break;
    }
    case 3: {
      const int i = below[0], j = below[1], k = below[2], l = above[0];
      const Vec3 qi = cross(i, l), qj = cross(j, l), qk = cross(k, l);
      sum.addPrism(p[i], p[j], p[k], qi, qj, qk);
      result.cross_section = 0.5 * (qj - qi).cross(qk - qi).norm();
      break;
    }
    default:
      sum.add(p[0], p[1], p[2], p[3]);
      break;
  }
  // The pieces of one convex region share an orientation, so |sum| is the volume.
  if (sum.six_volume == 0.0) {
    result.cross_section = 0.0;
    return result;
  }
  result.volume = std::abs(sum.six_volume) / 6.0;
  result.centroid = origin + sum.moment / (4.0 * sum.six_volume);
  return result;
}

}  // namespace fracture::collide
