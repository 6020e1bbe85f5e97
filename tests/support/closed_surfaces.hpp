#pragma once
// Closed, outward-wound triangle surfaces for inside tests: a cube whose faces are n x n
// grids of split squares (so points on the grid lines meet edges and vertices shared
// by many triangles), and an icosphere (a subdivided icosahedron pushed onto the sphere,
// a convex polyhedron inscribed in it).
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::test {

struct ClosedSurface {
  std::vector<sim::Vec3> vertices;
  std::vector<std::array<int32_t, 3>> triangles;
};

// The cube [-h, h]^3, each face an n x n grid, wound counter-clockwise seen from outside.
inline ClosedSurface gridCube(double h, int n) {
  ClosedSurface s;
  std::map<std::array<long, 3>, int32_t> index;  // weld on the integer lattice
  const auto vertex = [&](const std::array<long, 3>& k) {
    auto [it, fresh] = index.emplace(k, int32_t(s.vertices.size()));
    if (fresh) s.vertices.emplace_back(h * (2.0 * k[0] / n - 1), h * (2.0 * k[1] / n - 1), h * (2.0 * k[2] / n - 1));
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;  // (u, v, axis) right-handed
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<int32_t, 4> q;
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int c = 0; c < 4; ++c) {
            std::array<long, 3> k;
            k[axis] = side * n;
            k[u] = i + di[c];
            k[v] = j + dj[c];
            q[c] = vertex(k);
          }
          // (u, v) counter-clockwise has normal +axis: right for side 1, reversed for side 0.
          if (side == 1) {
            s.triangles.push_back({q[0], q[1], q[2]});
            s.triangles.push_back({q[0], q[2], q[3]});
          } else {
            s.triangles.push_back({q[0], q[2], q[1]});
            s.triangles.push_back({q[0], q[3], q[2]});
          }
        }
    }
  return s;
}

// An icosahedron subdivided `levels` times, vertices on the sphere of `radius` about 0.
inline ClosedSurface icosphere(double radius, int levels) {
  ClosedSurface s;
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double v[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (const auto& p : v) s.vertices.push_back(radius * sim::Vec3(p[0], p[1], p[2]).normalized());
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int32_t, int32_t>, int32_t> mid;
    const auto middle = [&](int32_t a, int32_t b) {
      auto [it, fresh] = mid.emplace(std::minmax(a, b), int32_t(s.vertices.size()));
      if (fresh) s.vertices.push_back(radius * (s.vertices[a] + s.vertices[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int32_t, 3>> finer;
    for (const auto& f : s.triangles) {
      const int32_t ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    s.triangles = std::move(finer);
  }
  return s;
}

}  // namespace fracture::test
