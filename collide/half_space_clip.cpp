#include "collide/half_space_clip.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

namespace fracture::collide {

namespace {

struct Accum {
  double volume = 0;
  Vec3 moment = Vec3::Zero();
  void add(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    const double v = std::abs(sim::signedVolume(a, b, c, d));
    volume += v;
    moment += v * (a + b + c + d) / 4.0;
  }
};

Vec3 cut(const Vec3& a, double da, const Vec3& b, double db) {
  // da < 0 <= db (signed distances): the point where the edge crosses the plane.
  return a + (da / (da - db)) * (b - a);
}

}  // namespace

HalfSpaceOverlap clipBelowPlane(const std::array<Vec3, 4>& x, const Vec3& n, double d) {
  std::array<double, 4> s;
  int below[4], above[4], nb = 0, na = 0;
  for (int i = 0; i < 4; ++i) {
    s[i] = n.dot(x[i]) - d;
    if (s[i] < 0)
      below[nb++] = i;
    else
      above[na++] = i;
  }
  HalfSpaceOverlap out;
  if (nb == 0) return out;
  Accum acc;
  if (nb == 4) {
    acc.add(x[0], x[1], x[2], x[3]);
  } else if (nb == 1) {
    const int a = below[0];
    const Vec3 p0 = cut(x[a], s[a], x[above[0]], s[above[0]]);
    const Vec3 p1 = cut(x[a], s[a], x[above[1]], s[above[1]]);
    const Vec3 p2 = cut(x[a], s[a], x[above[2]], s[above[2]]);
    acc.add(x[a], p0, p1, p2);
    out.crossSection = 0.5 * (p1 - p0).cross(p2 - p0).norm();
  } else if (nb == 3) {
    // Whole tet minus the small tet at the one vertex above.
    const int c = above[0];
    const Vec3 p0 = cut(x[below[0]], s[below[0]], x[c], s[c]);
    const Vec3 p1 = cut(x[below[1]], s[below[1]], x[c], s[c]);
    const Vec3 p2 = cut(x[below[2]], s[below[2]], x[c], s[c]);
    Accum whole, cap;
    whole.add(x[0], x[1], x[2], x[3]);
    cap.add(x[c], p0, p1, p2);
    acc.volume = whole.volume - cap.volume;
    acc.moment = whole.moment - cap.moment;
    out.crossSection = 0.5 * (p1 - p0).cross(p2 - p0).norm();
  } else {
    // Two below (a, b), two above (c, e): a prism with triangles (a, pac, pae) and
    // (b, pbc, pbe), split into three tetrahedra.
    const int a = below[0], b = below[1], c = above[0], e = above[1];
    const Vec3 pac = cut(x[a], s[a], x[c], s[c]), pae = cut(x[a], s[a], x[e], s[e]);
    const Vec3 pbc = cut(x[b], s[b], x[c], s[c]), pbe = cut(x[b], s[b], x[e], s[e]);
    acc.add(x[a], pac, pae, pbe);
    acc.add(x[a], pac, pbc, pbe);
    acc.add(x[a], x[b], pbc, pbe);
    // The section is the quadrilateral pac, pbc, pbe, pae.
    out.crossSection = 0.5 * ((pbc - pac).cross(pbe - pac).norm() + (pbe - pac).cross(pae - pac).norm());
  }
  out.volume = acc.volume;
  if (acc.volume > 0) out.centroid = acc.moment / acc.volume;
  return out;
}

std::array<double, 4> barycentric(const std::array<Vec3, 4>& x, const Vec3& p) {
  sim::Mat3 m;
  m << x[1] - x[0], x[2] - x[0], x[3] - x[0];
  const Vec3 l = m.fullPivLu().solve(p - x[0]);
  return {1 - l.sum(), l[0], l[1], l[2]};
}

}  // namespace fracture::collide
