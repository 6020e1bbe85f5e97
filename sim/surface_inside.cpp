#include "sim/surface_inside.hpp"

#include <cmath>

#include "sim/triangle_closest_point.hpp"

namespace fracture::sim {

SurfaceInside::SurfaceInside(const std::vector<Vec3>& vertices, const std::vector<std::array<int32_t, 3>>& triangles) {
  lo_ = Vec3::Constant(INFINITY);
  hi_ = Vec3::Constant(-INFINITY);
  for (const Vec3& v : vertices) {
    lo_ = lo_.cwiseMin(v);
    hi_ = hi_.cwiseMax(v);
  }
  tolerance_ = vertices.empty() ? 0 : 1e-9 * (hi_ - lo_).norm();
  for (const auto& t : triangles) {
    const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    const double area2 = (b - a).cross(c - a).norm();
    if (!(area2 > 0)) continue;
    triangles_.push_back({a, b, c});
    doubleArea_.push_back(area2);
  }
}

double SurfaceInside::windingNumber(const Vec3& p) const {
  double sum = 0;  // of Omega / 2
  for (const auto& t : triangles_) {
    const Vec3 a = t[0] - p, b = t[1] - p, c = t[2] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double det = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    sum += std::atan2(det, den);
  }
  return sum / (2 * M_PI);
}

// Only triangles whose plane passes within the tolerance are measured exactly:
// |a . (b x c)| is the distance to the plane times doubleArea.
bool SurfaceInside::onSurface(const Vec3& p) const {
  for (std::size_t k = 0; k < triangles_.size(); ++k) {
    const auto& t = triangles_[k];
    const double det = (t[0] - p).dot((t[1] - p).cross(t[2] - p));
    if (std::abs(det) > tolerance_ * doubleArea_[k]) continue;
    if ((closestPointOnTriangle(p, t[0], t[1], t[2]).point - p).norm() <= tolerance_) return true;
  }
  return false;
}

bool SurfaceInside::contains(const Vec3& p) const {
  const Vec3 margin = Vec3::Constant(tolerance_);
  if ((p.array() < (lo_ - margin).array()).any() || (p.array() > (hi_ + margin).array()).any()) return false;
  return onSurface(p) || windingNumber(p) > 0.5;
}

}  // namespace fracture::sim
