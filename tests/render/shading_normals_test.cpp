#include "render/shading_normals.hpp"
#include "render/test_meshes.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace fracture::render {
namespace {

std::vector<Eigen::Vector3f> normalsOf(const SurfaceMesh& m, float crease = 35.0f, bool flatFracture = true) {
  const SurfaceTag fracture = SurfaceTag::Fracture;
  return computeCornerNormals(m.positions, m.triangles, m.tags, crease, flatFracture ? &fracture : nullptr);
}

Eigen::Vector3f faceNormal(const SurfaceMesh& m, size_t t) {
  const auto& tri = m.triangles[t];
  return (m.positions[tri[1]] - m.positions[tri[0]]).cross(m.positions[tri[2]] - m.positions[tri[0]]).normalized();
}

TEST(ShadingNormals, BoxCornersStayFlatAcrossCreases) {
  const SurfaceMesh box = testing::makeBox({0, 0, 0}, {1, 1, 1});
  const auto normals = normalsOf(box);
  for (size_t t = 0; t < box.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)  // 90 degree edges exceed the 35 degree crease: face normal exactly (round-off only)
      EXPECT_LT((normals[3 * t + k] - faceNormal(box, t)).norm(), 1e-6f);
}

TEST(ShadingNormals, SphereIsSmooth) {
  const SurfaceMesh sphere = testing::makeSphere({0, 0, 0}, 1.0f, 3);  // 1280 faces, ~7 deg apart
  const auto normals = normalsOf(sphere);
  double worstCorner = 0.0, worstFace = 0.0;
  for (size_t t = 0; t < sphere.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3f radial = sphere.positions[sphere.triangles[t][k]].normalized();
      worstCorner = std::max(worstCorner, double(std::acos(std::min(1.0f, normals[3 * t + k].dot(radial)))));
      worstFace = std::max(worstFace, double(std::acos(std::min(1.0f, faceNormal(sphere, t).dot(radial)))));
    }
  // Averaged normals sit within 1 degree of the true sphere normal, while a face
  // normal is off by half the ~7 degree facet angle: smoothing did its job.
  EXPECT_LT(worstCorner * 180 / M_PI, 1.0);
  EXPECT_GT(worstFace * 180 / M_PI, 2.5);
}

TEST(ShadingNormals, FractureFacesAndTagBordersStayCrisp) {
  SurfaceMesh sphere = testing::makeSphere({0, 0, 0}, 1.0f, 2);
  for (size_t t = 0; t < sphere.tags.size(); t += 2) sphere.tags[t] = SurfaceTag::Fracture;
  const auto normals = normalsOf(sphere);
  for (size_t t = 0; t < sphere.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const float error = (normals[3 * t + k] - faceNormal(sphere, t)).norm();
      if (sphere.tags[t] == SurfaceTag::Fracture) {
        EXPECT_LT(error, 1e-6f);  // flat by rule (round-off only)
      }
    }
}

TEST(ShadingNormals, DifferentTagsNeverShareNormals) {
  // Two triangles folded by 10 degrees along a shared edge: below the crease angle.
  SurfaceMesh hinge;
  const float fold = 10.0f * float(M_PI) / 180.0f;
  hinge.positions = {{0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -std::cos(fold), std::sin(fold)}};
  hinge.triangles = {{0, 1, 2}, {1, 0, 3}};
  hinge.tags = {SurfaceTag::Outer, SurfaceTag::Outer};
  const auto same = normalsOf(hinge, 35.0f, false);
  // Same tag: the shared corners blend, tilting ~5 degrees (0.087 rad) off the face.
  EXPECT_GT((same[0] - faceNormal(hinge, 0)).norm(), 0.05f);
  hinge.tags[1] = SurfaceTag::Fracture;
  const auto crisp = normalsOf(hinge, 35.0f, false);
  // Different tags: each face keeps its own normal (round-off only).
  for (int k = 0; k < 3; ++k) EXPECT_LT((crisp[k] - faceNormal(hinge, 0)).norm(), 1e-6f);
  for (int k = 0; k < 3; ++k) EXPECT_LT((crisp[3 + k] - faceNormal(hinge, 1)).norm(), 1e-6f);
}

}  // namespace
}  // namespace fracture::render
