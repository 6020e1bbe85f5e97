#pragma once
// Small fixed meshes shared by the render tests.

#include "render/surface_mesh.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>

namespace fracture::render::testing {

// Axis-aligned box [lo, hi] with 8 shared vertices (so the crease test, not the
// vertex layout, keeps its faces flat), turned by `yawDegrees` about its vertical
// axis. Faces in order -x, +x, -y, +y, -z, +z, two triangles each; the face listed
// in `fractureFace` (0-5, or -1) is tagged Fracture.
inline SurfaceMesh makeBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float yawDegrees = 0.0f,
                           int fractureFace = -1) {
  SurfaceMesh mesh;
  const Eigen::Vector3f c = 0.5f * (lo + hi);
  const Eigen::AngleAxisf yaw(yawDegrees * std::numbers::pi_v<float> / 180.0f, Eigen::Vector3f::UnitZ());
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f p((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    mesh.positions.push_back(c + yaw * (p - c));
  }
  // Quads counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (int f = 0; f < 6; ++f) {
    const auto* q = quads[f];
    const SurfaceTag tag = f == fractureFace ? SurfaceTag::Fracture : SurfaceTag::Outer;
    mesh.triangles.push_back({uint32_t(q[0]), uint32_t(q[1]), uint32_t(q[2])});
    mesh.triangles.push_back({uint32_t(q[0]), uint32_t(q[2]), uint32_t(q[3])});
    mesh.tags.push_back(tag);
    mesh.tags.push_back(tag);
  }
  return mesh;
}

// Icosphere: `subdivisions` = 0 gives 20 triangles, each level multiplies by 4.
inline SurfaceMesh makeSphere(const Eigen::Vector3f& center, float radius, int subdivisions,
                              SurfaceTag tag = SurfaceTag::Outer) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<Eigen::Vector3f> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (auto& v : p) v.normalize();
  std::vector<std::array<uint32_t, 3>> tris = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                               {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoints;
    auto mid = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      if (auto it = midpoints.find(key); it != midpoints.end()) return it->second;
      p.push_back((p[a] + p[b]).normalized());
      return midpoints[key] = uint32_t(p.size() - 1);
    };
    std::vector<std::array<uint32_t, 3>> next;
    for (const auto& tri : tris) {
      const uint32_t ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({tri[0], ab, ca});
      next.push_back({tri[1], bc, ab});
      next.push_back({tri[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  SurfaceMesh mesh;
  for (const auto& v : p) mesh.positions.push_back(center + radius * v);
  mesh.triangles = std::move(tris);
  mesh.tags.assign(mesh.triangles.size(), tag);
  return mesh;
}

// The golden scene: a 0.2 m box resting on the floor z = 0, turned 25 degrees, with
// its -y face (towards the default camera) tagged Fracture.
inline SurfaceMesh makeGoldenBox() {
  return makeBox({-0.1f, -0.1f, 0.0f}, {0.1f, 0.1f, 0.2f}, 25.0f, 2);
}

}  // namespace fracture::render::testing
