#pragma once
// Nearest-surface queries against a closed, consistently oriented triangle mesh (a rigid
// obstacle's shape, in its own frame): the nearest point within a reach, the outward
// normal of its triangle and the signed distance (negative inside). A uniform grid over
// the triangles' boxes inflated by the reach keeps a query to the few nearby triangles.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::collide {

class TriangleMeshDistance {
public:
  /// vertices: shape frame, m; triangles: counter-clockwise seen from outside. reach, m:
  /// the largest |signed distance| a query reports (deeper points are not found).
  TriangleMeshDistance(std::vector<sim::Vec3> vertices, std::vector<std::array<int32_t, 3>> triangles,
                       double reach);

  struct Hit {
    sim::Vec3 point;   ///< nearest surface point, shape frame, m
    sim::Vec3 normal;  ///< outward unit normal of its triangle
    double signedDistance = 0;  ///< (y - point).normal sign times |y - point|, m
  };
  /// The nearest surface point within reach of y; false if none. The sign is taken from
  /// the nearest triangle's normal, which is right for a face, and for an edge or vertex
  /// of a closed mesh whenever the point is nearer to it than to any other feature.
  bool nearest(const sim::Vec3& y, Hit& hit) const;

  double reach() const { return reach_; }
  /// Radius of the sphere about the shape origin that holds every vertex, m.
  double boundingRadius() const { return radius_; }

private:
  struct CellKey {
    int32_t x, y, z;
    bool operator==(const CellKey&) const = default;
  };
  struct CellHash {
    std::size_t operator()(const CellKey& k) const {
      return (std::size_t(uint32_t(k.x)) * 73856093u) ^ (std::size_t(uint32_t(k.y)) * 19349663u) ^
             (std::size_t(uint32_t(k.z)) * 83492791u);
    }
  };
  CellKey cellOf(const sim::Vec3& y) const;

  std::vector<sim::Vec3> vertices_;
  std::vector<std::array<int32_t, 3>> triangles_;
  std::vector<sim::Vec3> normals_;
  double reach_ = 0, cell_ = 0, radius_ = 0;
  std::unordered_map<CellKey, std::vector<int32_t>, CellHash> grid_;
};

}  // namespace fracture::collide
