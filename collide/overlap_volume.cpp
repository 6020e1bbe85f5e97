#include "collide/overlap_volume.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "sim/check.hpp"

namespace fracture::collide {

TetOverlap overlapMoments(const TetIntersection& intersection, const Tet& a, const Tet& b) {
  TetOverlap result;
  result.centroid = 0.5 * (vertexMean(a) + vertexMean(b));
  if (intersection.relation == TetRelation::Separated || intersection.count == 0 || intersection.overflow) {
    return result;
  }

  // Divergence theorem on the closed polyhedron, each polygon fanned into triangles
  // (v0, vk, vk+1) with the local origin as apex: a triangle's cone has signed volume
  // v0.(vk x vk+1) / 6 and centroid (v0 + vk + vk+1) / 4 (the apex is the origin).
  double six_volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of 6 V_cone (v0 + vk + vk+1)
  Eigen::Vector3d twice_area[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double twice_surface = 0.0;
  for (int p = 0; p < intersection.count; ++p) {
    const IntersectionPolygon& poly = intersection.polygon[p];
    const Eigen::Vector3d& v0 = poly.vertex[0];
    Eigen::Vector3d polygon_twice_area = Eigen::Vector3d::Zero();
    for (int k = 1; k + 1 < poly.count; ++k) {
      const Eigen::Vector3d& v1 = poly.vertex[k];
      const Eigen::Vector3d& v2 = poly.vertex[k + 1];
      const double cone = v0.dot(v1.cross(v2));
      six_volume += cone;
      moment += cone * (v0 + v1 + v2);
      polygon_twice_area += (v1 - v0).cross(v2 - v0);
    }
    twice_area[poly.source == FaceSource::A ? 0 : 1] += polygon_twice_area;
    twice_surface += polygon_twice_area.norm();
  }
  const double length = intersection.length_scale;
  if (!(six_volume > 6.0 * kOverlapRelativeVolumeTolerance * length * length * length)) return result;

  result.volume = six_volume / 6.0;
  // P = A n B lies inside both tets (rounding aside).
  FRACTURE_DCHECK(six_volume <= (1 + 1e-9) * std::min(std::abs(sixSignedVolume(a)), std::abs(sixSignedVolume(b))) +
                                    1e-12 * length * length * length,
                  "overlap volume " + std::to_string(result.volume) + " m^3 exceeds a tet's volume");
  result.centroid = intersection.origin + moment / (4.0 * six_volume);
  result.surface_area = 0.5 * twice_surface;
  result.relation = intersection.relation;
  if (intersection.relation == TetRelation::Clipped) {
    result.area_normal_a = 0.5 * twice_area[0];
    result.area_normal_b = 0.5 * twice_area[1];
  }  // containment: P is one whole tet, its closed surface sums to zero exactly
  return result;
}

TetOverlap overlapVolume(const Tet& a, const Tet& b) { return overlapMoments(intersectTets(a, b), a, b); }

Eigen::Vector3d separatingDirection(const TetOverlap& overlap, const Tet& a, const Tet& b) {
  if (!(overlap.volume > 0.0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d from_normals = 0.5 * (overlap.area_normal_b - overlap.area_normal_a);
  const double length = from_normals.norm();
  // Rounding leaves about 1e-16 of the surface area in a sum that should vanish; 1e-9 keeps
  // well clear of it while still trusting the normal of a tet that pokes out by a hair.
  if (length > 1e-9 * overlap.surface_area) return from_normals / length;
  const Eigen::Vector3d from_centres = vertexMean(a) - vertexMean(b);
  const double centre_distance = from_centres.norm();
  if (centre_distance > kContactRelativeTolerance * std::cbrt(overlap.volume)) {
    return from_centres / centre_distance;
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Vector3d surfaceAreaNormal(const TetIntersection& intersection, const Tet& b, unsigned mask_a,
                                  unsigned mask_b) {
  Eigen::Vector3d twice[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  if (intersection.relation == TetRelation::Separated || intersection.overflow) return Eigen::Vector3d::Zero();
  Tet local_b;
  for (int i = 0; i < 4; ++i) local_b[i] = b[i] - intersection.origin;
  const TetPlanes planes_b = tetPlanes(local_b);
  // Same snapping scale as the clip (kContactRelativeTolerance L), widened 1000x for the
  // polygon's own rounding; normals parallel to 1e-6 rad.
  const double on_plane = 1e3 * kContactRelativeTolerance * intersection.length_scale;
  for (int p = 0; p < intersection.count; ++p) {
    const IntersectionPolygon& poly = intersection.polygon[p];
    const int side = poly.source == FaceSource::A ? 0 : 1;
    if (!(((side == 0 ? mask_a : mask_b) >> poly.face) & 1u)) continue;
    const Eigen::Vector3d& v0 = poly.vertex[0];
    Eigen::Vector3d twice_area = Eigen::Vector3d::Zero();
    for (int k = 1; k + 1 < poly.count; ++k) twice_area += (poly.vertex[k] - v0).cross(poly.vertex[k + 1] - v0);
    if (side == 0) {
      const double length = twice_area.norm();
      bool flush = false;
      for (int g = 0; g < 4 && !flush && length > 0; ++g)
        flush = (mask_b >> g & 1u) && planes_b.normal[g].dot(twice_area) > (1 - 1e-12) * length &&
                std::abs(planes_b.signedDistance(g, v0)) < on_plane;
      if (flush) continue;
    }
    twice[side] += twice_area;
  }
  return 0.25 * (twice[1] - twice[0]);
}

}  // namespace fracture::collide
