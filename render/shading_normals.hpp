#pragma once
// Per-corner shading normals: smooth across unbroken surface, crisp at creases and
// cracks. A corner's normal averages the face normals of the triangles around its
// vertex that carry the same tag and bend away by less than the crease angle.

#include "render/surface_mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <span>
#include <vector>

namespace fracture::render {

// positions   #V world positions, m (all referenced ones finite)
// triangles   #T vertex indices, counter-clockwise from outside, non-degenerate
// tags        #T
// creaseAngleDegrees  neighbours bent by more than this do not share a normal
// flatTag     faces with this tag always get their face normal (pass nullptr for none)
// returns     3 * #T unit normals, corner k of triangle t at [3 t + k]
std::vector<Eigen::Vector3f> computeCornerNormals(std::span<const Eigen::Vector3f> positions,
                                                  std::span<const std::array<uint32_t, 3>> triangles,
                                                  std::span<const SurfaceTag> tags,
                                                  float creaseAngleDegrees, const SurfaceTag* flatTag);

}  // namespace fracture::render
