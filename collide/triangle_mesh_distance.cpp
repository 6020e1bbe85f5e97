#include "collide/triangle_mesh_distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/triangle_closest_point.hpp"

namespace fracture::collide {

using sim::Vec3;

TriangleMeshDistance::TriangleMeshDistance(std::vector<Vec3> vertices, std::vector<std::array<int32_t, 3>> triangles,
                                           double reach)
    : vertices_(std::move(vertices)), triangles_(std::move(triangles)), reach_(reach) {
  for (const Vec3& v : vertices_) radius_ = std::max(radius_, v.norm());
  std::vector<double> extents;
  for (const auto& t : triangles_) {
    const Vec3 n = (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]);
    normals_.push_back(n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero());
    Vec3 lo = vertices_[t[0]].cwiseMin(vertices_[t[1]]).cwiseMin(vertices_[t[2]]);
    Vec3 hi = vertices_[t[0]].cwiseMax(vertices_[t[1]]).cwiseMax(vertices_[t[2]]);
    extents.push_back((hi - lo).maxCoeff());
  }
  // Cells about the median triangle size (never below twice the reach): a query looks at
  // one cell, and a typical triangle covers a few.
  std::vector<double> sorted = extents;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  cell_ = std::max(2 * reach_, sorted.empty() ? reach_ : sorted[sorted.size() / 2]);
  if (!(cell_ > 0)) cell_ = 1;
  for (std::size_t i = 0; i < triangles_.size(); ++i) {
    const auto& t = triangles_[i];
    Vec3 lo = vertices_[t[0]].cwiseMin(vertices_[t[1]]).cwiseMin(vertices_[t[2]]);
    Vec3 hi = vertices_[t[0]].cwiseMax(vertices_[t[1]]).cwiseMax(vertices_[t[2]]);
    lo.array() -= reach_;
    hi.array() += reach_;
    const CellKey a = cellOf(lo), b = cellOf(hi);
    for (int32_t x = a.x; x <= b.x; ++x)
      for (int32_t y = a.y; y <= b.y; ++y)
        for (int32_t z = a.z; z <= b.z; ++z) grid_[{x, y, z}].push_back(int32_t(i));
  }
}

TriangleMeshDistance::CellKey TriangleMeshDistance::cellOf(const Vec3& y) const {
  return {int32_t(std::floor(y.x() / cell_)), int32_t(std::floor(y.y() / cell_)), int32_t(std::floor(y.z() / cell_))};
}

bool TriangleMeshDistance::nearest(const Vec3& y, Hit& hit) const {
  const auto it = grid_.find(cellOf(y));
  if (it == grid_.end()) return false;
  double best = reach_ * reach_;
  int found = -1;
  Vec3 point;
  for (int32_t i : it->second) {
    const auto& t = triangles_[i];
    const Vec3 q = sim::closestPointOnTriangle(y, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]).point;
    const double d = (y - q).squaredNorm();
    if (d < best || (d == best && found >= 0 && i < found)) {
      best = d;
      found = i;
      point = q;
    }
  }
  if (found < 0) return false;
  hit.point = point;
  hit.normal = normals_[found];
  const double distance = std::sqrt(best);
  hit.signedDistance = (y - point).dot(hit.normal) < 0 ? -distance : distance;
  return true;
}

}  // namespace fracture::collide
