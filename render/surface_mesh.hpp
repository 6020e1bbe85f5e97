#pragma once
// The only geometry the renderer understands: triangles with a tag per face.
// render/ knows nothing of the simulation; app/ extracts these from the tet mesh.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace fracture::render {

// What a face is, so it can be drawn differently: fracture faces get their own colour
// and flat normals so cracks read as crisp edges.
enum class SurfaceTag : uint8_t { Outer = 0, Fracture = 1, Obstacle = 2, Ground = 3 };
inline constexpr int kSurfaceTagCount = 4;

struct SurfaceMesh {
  std::vector<Eigen::Vector3f> positions;            // #V world positions, m (z up)
  std::vector<std::array<uint32_t, 3>> triangles;    // #T counter-clockwise seen from outside
  std::vector<SurfaceTag> tags;                      // #T, one per triangle
  int material = 0;  // index into RenderSettings::bodyMaterials, -1 = by tag only
  // Empty, or #T: each face's own index into RenderSettings::bodyMaterials in place of
  // `material` (-1 = by tag only), so one body can show the parts of several materials.
  std::vector<int> faceMaterial;
};

// Axis-aligned box in world space, m. Empty when min > max.
struct Bounds {
  Eigen::Vector3f min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f max = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Eigen::Vector3f& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  Eigen::Vector3f center() const { return 0.5f * (min + max); }
  // Radius of the bounding sphere around center(), m.
  float radius() const { return empty() ? 0.0f : 0.5f * (max - min).norm(); }
};

// Bounds of every finite vertex referenced by a triangle (NaN vertices are ignored so
// a blown-up body does not wreck the framing).
Bounds computeBounds(std::span<const SurfaceMesh> meshes);

}  // namespace fracture::render
