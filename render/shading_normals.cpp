#include "render/shading_normals.hpp"

#include <Eigen/Geometry>
#include <tbb/parallel_for.h>

#include <cmath>
#include <numbers>

namespace fracture::render {

std::vector<Eigen::Vector3f> computeCornerNormals(std::span<const Eigen::Vector3f> positions,
                                                  std::span<const std::array<uint32_t, 3>> triangles,
                                                  std::span<const SurfaceTag> tags,
                                                  float creaseAngleDegrees, const SurfaceTag* flatTag) {
  const size_t nTri = triangles.size();
  // Area-weighted face normals (the cross product's length is twice the area), so a
  // sliver next to a big face barely tilts the shared normal.
  std::vector<Eigen::Vector3f> faceArea(nTri);
  std::vector<Eigen::Vector3f> faceUnit(nTri);
  for (size_t t = 0; t < nTri; ++t) {
    const auto& tri = triangles[t];
    faceArea[t] = (positions[tri[1]] - positions[tri[0]]).cross(positions[tri[2]] - positions[tri[0]]);
    faceUnit[t] = faceArea[t].normalized();
  }

  // Vertex -> incident triangles in compressed rows, filled in triangle order so the
  // summation order (and so the bits) never depends on threading.
  std::vector<uint32_t> rowStart(positions.size() + 1, 0);
  for (const auto& tri : triangles)
    for (uint32_t v : tri) ++rowStart[v + 1];
  for (size_t v = 0; v < positions.size(); ++v) rowStart[v + 1] += rowStart[v];
  std::vector<uint32_t> incident(rowStart.back());
  std::vector<uint32_t> fill(rowStart.begin(), rowStart.end() - 1);
  for (size_t t = 0; t < nTri; ++t)
    for (uint32_t v : triangles[t]) incident[fill[v]++] = uint32_t(t);

  const float cosCrease = std::cos(creaseAngleDegrees * std::numbers::pi_v<float> / 180.0f);
  std::vector<Eigen::Vector3f> corners(3 * nTri);
  tbb::parallel_for(size_t(0), nTri, [&](size_t t) {
    if (flatTag && tags[t] == *flatTag) {
      for (int k = 0; k < 3; ++k) corners[3 * t + k] = faceUnit[t];
      return;
    }
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = triangles[t][k];
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (uint32_t i = rowStart[v]; i < rowStart[v + 1]; ++i) {
        const uint32_t u = incident[i];
        if (tags[u] == tags[t] && faceUnit[u].dot(faceUnit[t]) >= cosCrease) sum += faceArea[u];
      }
      // The triangle itself always passes the test, so sum is never zero for a
      // non-degenerate face; the fallback guards against cancellation.
      const float len = sum.norm();
      corners[3 * t + k] = len > 0.0f ? Eigen::Vector3f(sum / len) : faceUnit[t];
    }
  });
  return corners;
}

}  // namespace fracture::render
