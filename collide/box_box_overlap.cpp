#include "collide/box_box_overlap.hpp"

#include <algorithm>

#include "collide/kuhn_tets.hpp"
#include "collide/overlap_volume.hpp"

namespace fracture::collide {

namespace {

// Box A moving through the depth field of box B: side 0 is A.
RigidFieldOverlap fieldOverlap(const RigidPose& a, const Vec3& half_a, const RigidPose& b, const Vec3& half_b) {
  RigidFieldOverlap o;
  o.centre = {a.position, b.position};
  if ((a.position - b.position).norm() >= half_a.norm() + half_b.norm()) return o;  // bounding spheres apart
  const KuhnTets& kuhn = kuhnTets();
  const Mat3 ra = a.orientation.toRotationMatrix(), rb = b.orientation.toRotationMatrix();
  std::array<Tet, 6> ta;
  for (int t = 0; t < 6; ++t)
    for (int i = 0; i < 4; ++i) ta[t][i] = a.position + ra * kuhn.corners[t][i].cwiseProduct(half_a);
  Vec3 moment = Vec3::Zero();
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2, j = (axis + 1) % 3, k = (axis + 2) % 3;
    const double side = f % 2 ? 1.0 : -1.0, h = half_b[axis];
    const double low = std::max(0.0, h - std::min(half_b[j], half_b[k]));
    const Vec3 out = side * rb.col(axis);  // the face's outward normal: phi = h - out . (x - c_B)
    const auto phi = [&](const Vec3& x) { return h - out.dot(x - b.position); };
    // The frustum's corners from the cube's (+-1, +-1, +-1): the third coordinate picks
    // the height t (low or h), the first two the sides at that height.
    std::array<Tet, 6> region;
    for (int t = 0; t < 6; ++t)
      for (int i = 0; i < 4; ++i) {
        const Vec3& c = kuhn.corners[t][i];
        const double height = c.z() < 0 ? low : h;
        Vec3 local = Vec3::Zero();
        local[axis] = side * height;
        local[j] = c.x() * (half_b[j] - h + height);
        local[k] = c.y() * (half_b[k] - h + height);
        region[t][i] = b.position + rb * local;
      }
    for (int ia = 0; ia < 6; ++ia)
      for (const Tet& y : region) {
        const TetIntersection inter = intersectTets(ta[ia], y);
        if (inter.relation == TetRelation::Separated) continue;
        const TetOverlap piece = overlapMoments(inter, ta[ia], y);
        if (!(piece.volume > 0)) continue;
        o.volume += piece.volume;
        moment += piece.volume * piece.centroid;
        o.psi += piece.volume * phi(piece.centroid);  // phi is linear on the piece
        for (int p = 0; p < inter.count; ++p) {
          const IntersectionPolygon& poly = inter.polygon[p];
          if (poly.source != FaceSource::A || !((kuhn.surfaceMask[ia] >> poly.face) & 1u)) continue;
          const Vec3 v0 = inter.origin + poly.vertex[0];
          for (int q = 1; q + 1 < poly.count; ++q) {
            const Vec3 v1 = inter.origin + poly.vertex[q], v2 = inter.origin + poly.vertex[q + 1];
            const Vec3 area = 0.5 * (v1 - v0).cross(v2 - v0);  // outward: out of A
            o.section += area;
            o.dPsidx[0] += phi((v0 + v1 + v2) / 3) * area;
            const Vec3 mid[3] = {0.5 * (v0 + v1), 0.5 * (v1 + v2), 0.5 * (v2 + v0)};
            Vec3 first = Vec3::Zero();  // 3 / area x the integral of (x - c_A) phi
            for (const Vec3& m : mid) first += phi(m) * (m - a.position);
            o.dPsidtheta[0] += (first / 3).cross(area);
            const double size = area.norm();
            if (!(size > 0)) continue;
            const Vec3 normal = area / size;
            for (const Vec3& m : mid) {  // g g^T is quadratic in x: the edge midpoints are exact
              Eigen::Matrix<double, 6, 1> g;
              g << normal, (m - a.position).cross(normal);
              o.damping += (size / 3) * g * g.transpose();
            }
          }
        }
      }
  }
  if (!(o.volume > 0)) {
    RigidFieldOverlap empty;
    empty.centre = o.centre;
    return empty;
  }
  o.centroid = moment / o.volume;
  o.dPsidx[1] = -o.dPsidx[0];
  o.dPsidtheta[1] = -o.dPsidtheta[0] - (a.position - b.position).cross(o.dPsidx[0]);
  return o;
}

}  // namespace

RigidFieldOverlap boxBoxOverlap(const RigidPose& a, const Vec3& half_a, const RigidPose& b, const Vec3& half_b) {
  if (!(half_a.minCoeff() > half_b.minCoeff())) return fieldOverlap(a, half_a, b, half_b);
  RigidFieldOverlap o = fieldOverlap(b, half_b, a, half_a);  // A gives the field
  std::swap(o.centre[0], o.centre[1]);
  std::swap(o.dPsidx[0], o.dPsidx[1]);
  std::swap(o.dPsidtheta[0], o.dPsidtheta[1]);
  o.section = -o.section;  // dV/dx_A = -dV/dx_B
  // The damper on B's surface inside A, as a wrench about c_A: the same pressure z v_n
  // with the normals reversed (g g^T keeps its sign) and the moments taken about c_A.
  // Transport: g_A = (N, (x - c_A) x N) = X g_B with X = [I 0; (c_B - c_A) x, I].
  Eigen::Matrix<double, 6, 6> x = Eigen::Matrix<double, 6, 6>::Identity();
  const Vec3 r = o.centre[1] - o.centre[0];
  x.block<3, 3>(3, 0) << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  o.damping = x * o.damping * x.transpose();
  return o;
}

}  // namespace fracture::collide
