#include "collide/mesh_obstacle_overlap.hpp"

#include <cmath>
#include <numbers>

namespace fracture::collide {

namespace {

// The signed distance of world point y from the mesh surface and its gradient (world),
// with the nearest point; false when out of reach.
struct SurfacePoint {
  Vec3 point, normal;
  double signedDistance = 0;
};
bool surfacePoint(const Vec3& y, const RigidPose& mesh, const TriangleMeshDistance& distance, SurfacePoint& out) {
  const Mat3 r = mesh.orientation.toRotationMatrix();
  TriangleMeshDistance::Hit hit;
  const Vec3 local = r.transpose() * (y - mesh.position);
  if (!distance.nearest(local, hit)) return false;
  // grad sd = (y - q) / sd; on the surface itself (sd = 0) the triangle's normal.
  const Vec3 n = hit.signedDistance != 0 ? Vec3((local - hit.point) / hit.signedDistance) : hit.normal;
  out.point = mesh.position + r * hit.point;
  out.normal = r * n.normalized();
  out.signedDistance = hit.signedDistance;
  return true;
}

}  // namespace

RigidOverlap sphereMeshOverlap(const Vec3& centre, double radius, const RigidPose& mesh,
                               const TriangleMeshDistance& distance) {
  RigidOverlap o;
  SurfacePoint s;
  if (!surfacePoint(centre, mesh, distance, s) || !(s.signedDistance < radius)) return o;
  // The cap beyond the tangent plane (as spherePlaneOverlap): V = pi d^2 (3r - d) / 3,
  // section pi d (2r - d), psi = pi d^3 (4r - d) / 12, d = r - sd < 2r within reach.
  const double d = std::min(radius - s.signedDistance, 2 * radius), r = radius, pi = std::numbers::pi;
  o.volume = pi * d * d * (3 * r - d) / 3;
  o.area = pi * d * (2 * r - d);
  o.psi = pi * d * d * d * (4 * r - d) / 12;
  o.normal = s.normal;
  o.point = centre - s.signedDistance * s.normal;  // q
  return o;
}

std::array<RigidOverlap, 8> boxMeshCorners(const RigidPose& box, const Vec3& half_extents, const RigidPose& mesh,
                                           const TriangleMeshDistance& distance) {
  std::array<RigidOverlap, 8> out;
  const Mat3 r = box.orientation.toRotationMatrix();
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner = box.position + r * Vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1).cwiseProduct(half_extents);
    SurfacePoint s;
    if (!surfacePoint(corner, mesh, distance, s) || !(s.signedDistance < 0)) continue;
    RigidOverlap& o = out[c];
    o.volume = -s.signedDistance;
    o.psi = 0.5 * o.volume * o.volume;
    o.area = 1;
    o.normal = s.normal;
    o.point = corner;
  }
  return out;
}

}  // namespace fracture::collide
