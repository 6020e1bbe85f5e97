#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/render_test_util.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace fracture::render {
namespace {

CameraSettings obliqueCamera() {
  CameraSettings c;
  c.mode = CameraSettings::Mode::Manual;
  c.position = {0.8f, -1.1f, 0.7f};
  c.lookAt = {0.05f, 0.02f, 0.1f};
  c.verticalFovDegrees = 40.0f;
  return c;
}

TEST(Camera, ProjectInvertsGenerateRay) {
  const Camera camera(obliqueCamera(), 160, 90);
  for (float px : {0.0f, 13.25f, 80.0f, 159.9f})
    for (float py : {0.0f, 44.5f, 89.9f})
      for (float t : {0.3f, 1.7f, 9.0f}) {
        const Ray ray = camera.generateRay(px, py);
        const Eigen::Vector3f p = camera.project(ray.origin + t * ray.direction);
        // Float round-off of a few ulps on coordinates below 200 px: 1e-3 px is ~100x that.
        EXPECT_NEAR(p.x(), px, 1e-3f);
        EXPECT_NEAR(p.y(), py, 1e-3f);
        EXPECT_GT(p.z(), 0.0f);  // in front of the camera
      }
}

TEST(Camera, GlMatricesMatchProject) {
  const Camera camera(obliqueCamera(), 160, 90);
  const Eigen::Matrix4f clip = camera.glProjection(0.01f, 50.0f) * camera.glView();
  for (const Eigen::Vector3f& x : {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.2f, 0.3f, -0.1f),
                                   Eigen::Vector3f(-0.4f, 0.1f, 0.5f)}) {
    const Eigen::Vector4f c = clip * x.homogeneous();
    // GL window coordinates have y up; our pixels have y down.
    const float wx = 0.5f * (c.x() / c.w() + 1.0f) * 160.0f;
    const float wy = 90.0f - 0.5f * (c.y() / c.w() + 1.0f) * 90.0f;
    const Eigen::Vector3f p = camera.project(x);
    EXPECT_NEAR(wx, p.x(), 1e-3f);  // same round-off budget as above
    EXPECT_NEAR(wy, p.y(), 1e-3f);
  }
}

// A small square facing the camera at `x_world`, 3 pixels across; lit only by a white
// sky in front of a black background, so pixel brightness is its coverage.
SurfaceMesh markerAt(const Camera& camera, const Eigen::Vector3f& x_world, int height, float fovDegrees) {
  const float depth = (x_world - camera.position()).dot(camera.forward());
  const float pixel = 2.0f * depth * std::tan(0.5f * fovDegrees * 3.14159265f / 180.0f) / float(height);
  const Eigen::Vector3f r = 1.5f * pixel * camera.right(), u = 1.5f * pixel * camera.up();
  SurfaceMesh m;
  m.positions = {x_world - r - u, x_world + r - u, x_world + r + u, x_world - r + u};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.tags = {SurfaceTag::Outer, SurfaceTag::Outer};
  m.material = -1;
  return m;
}

void checkMarkerLandsOnProjection(Backend backend) {
  FRACTURE_REQUIRE_BACKEND(backend);
  RenderSettings s = testing::smallSettings(96, 72, 64);
  s.camera = obliqueCamera();
  s.ground.enabled = false;
  s.background.zenith = s.background.horizon = Eigen::Vector3f::Zero();
  s.sun.intensity = 0.0f;
  s.sky.ambientOcclusion = false;
  s.sky.color = Eigen::Vector3f::Ones();
  s.sky.intensity = 1.0f;
  const Camera camera(s.camera, s.width, s.height);
  auto renderer = makeRenderer(backend);
  for (const Eigen::Vector3f& x : {Eigen::Vector3f(0.05f, 0.02f, 0.1f), Eigen::Vector3f(0.25f, 0.1f, 0.3f),
                                   Eigen::Vector3f(-0.3f, 0.2f, -0.05f)}) {
    const SurfaceMesh marker = markerAt(camera, x, s.height, s.camera.verticalFovDegrees);
    const Image image = renderer->render(std::span(&marker, 1), s);
    double sum = 0.0, sx = 0.0, sy = 0.0;
    for (int py = 0; py < image.height; ++py)
      for (int px = 0; px < image.width; ++px) {
        const double w = image.pixel(px, py)[1];
        sum += w;
        sx += w * (px + 0.5);  // pixel (i, j) has its centre at (i + 0.5, j + 0.5)
        sy += w * (py + 0.5);
      }
    ASSERT_GT(sum, 0.0) << "marker not visible";
    const Eigen::Vector3f expected = camera.project(x);
    // The brief's bound: the projected point lands within half a pixel of where the
    // renderer drew it (coverage centroid; 64 strata or 4x MSAA quantize it far finer).
    EXPECT_NEAR(sx / sum, expected.x(), 0.5) << backendName(backend);
    EXPECT_NEAR(sy / sum, expected.y(), 0.5) << backendName(backend);
  }
}

TEST(Camera, ProjectionMatchesEmbreeHits) { checkMarkerLandsOnProjection(Backend::Embree); }
TEST(Camera, ProjectionMatchesOsMesaRaster) { checkMarkerLandsOnProjection(Backend::OSMesa); }

TEST(Camera, DefaultFramingKeepsBoundsInView) {
  Bounds b;
  b.extend({-0.3f, -0.1f, 0.0f});
  b.extend({0.5f, 0.2f, 0.4f});
  for (int i = 0; i < 8; ++i) {
    const Camera camera(orbitCamera(b, i, 8, 160, 90), 160, 90);
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3f corner((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                                   (c & 4) ? b.max.z() : b.min.z());
      const Eigen::Vector3f p = camera.project(corner);
      // 12% margin on each side by construction (NDC 0.88 -> 6%..94% of the frame);
      // 0.01 px allows float round-off for the corner that sits exactly on it.
      EXPECT_GE(p.x(), 0.06f * 160 - 0.01f);
      EXPECT_LE(p.x(), 0.94f * 160 + 0.01f);
      EXPECT_GE(p.y(), 0.06f * 90 - 0.01f);
      EXPECT_LE(p.y(), 0.94f * 90 + 0.01f);
      EXPECT_GT(p.z(), 0.0f);
    }
  }
  // The view looks down on the scene: the eye is above the centre.
  EXPECT_GT(defaultCamera(b, 160, 90).position.z(), b.center().z());
}

}  // namespace
}  // namespace fracture::render
