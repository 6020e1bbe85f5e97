// The look of a scene (floor checker and fade, fog, sky occlusion distance, the sun's
// shadow frustum) is fixed by the camera, never by the frame's geometry: a chip flying
// far out must not rescale the floor of an animation whose camera stays put.
#include "render/lighting.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/test_meshes.hpp"
#include "render/render_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fracture::render {
namespace {

// The golden box, and a fixed camera framed on it once (as the app does on frame 0).
RenderSettings fixedCameraSettings(const SurfaceMesh& box) {
  RenderSettings s = testing::smallSettings();
  const SurfaceMesh meshes[] = {box};
  s.camera = defaultCamera(computeBounds(meshes), s.width, s.height, s.camera.verticalFovDegrees);
  return s;
}

// A 1 cm chip 20 m behind and above the camera: outside the view, out of reach of every
// sky-occlusion ray of what is in view, and off every visible point's sun ray (the sun
// is on the -y side, the chip behind the camera on its own side: the floor patch it
// could shadow is behind the camera too).
SurfaceMesh farChip(const CameraSettings& camera) {
  const Eigen::Vector3f back = (camera.position - camera.lookAt).normalized();
  const Eigen::Vector3f c = camera.position + 20.0f * back;
  return testing::makeBox(c - Eigen::Vector3f::Constant(0.005f), c + Eigen::Vector3f::Constant(0.005f));
}

TEST(Lighting, LookExtentComesFromTheCameraOrTheSettingsNeverTheGeometry) {
  RenderSettings s;
  s.camera.position = {0.0f, -3.0f, 4.0f};  // 5 m from the look-at point
  s.camera.lookAt = {0.0f, 0.0f, 0.0f};
  s.camera.verticalFovDegrees = 90.0f;      // tan(45 deg) = 1
  const ResolvedLighting l = resolveLighting(s, s.camera);
  // Half height of the view at 5 m with defaultCamera()'s 12% margin: 0.88 x 5 m.
  EXPECT_NEAR(l.sceneRadius, 4.4f, 1e-5f);
  EXPECT_EQ(l.sceneCenter, s.camera.lookAt);
  EXPECT_NEAR(l.aoDistance, 0.6f * 4.4f, 1e-5f);
  EXPECT_NEAR(l.floorFadeStart, 4.0f * 4.4f, 1e-4f);
  EXPECT_NEAR(l.checkerSize, 2.0f, 1e-6f);  // half the radius, 2.2 m, to the nearest 1-2-5 step
  // An explicit look extent wins over the camera's.
  s.look = {{1.0f, 2.0f, 0.0f}, 0.5f};
  const ResolvedLighting e = resolveLighting(s, s.camera);
  EXPECT_EQ(e.sceneRadius, 0.5f);
  EXPECT_EQ(e.sceneCenter, Eigen::Vector3f(1.0f, 2.0f, 0.0f));
}

TEST(Lighting, AFarChipOutOfViewChangesNoPixel) {
  // Zero tolerance: the same camera gives the same rays and sample pattern, and no ray
  // of the view can reach the chip (farChip), so every pixel is computed from the same
  // numbers; before the look was fixed the chip's bounds set the checker size, the fog
  // radii and the occlusion distance and the whole floor changed.
  const SurfaceMesh box = testing::makeGoldenBox();
  const RenderSettings s = fixedCameraSettings(box);
  const std::vector<SurfaceMesh> near = {box};
  const std::vector<SurfaceMesh> withChip = {box, farChip(s.camera)};
  for (Backend backend : testing::availableBackends()) {
    auto renderer = makeRenderer(backend);
    const Rgb8Image a = toSrgb8(renderer->render(near, s));
    const Rgb8Image b = toSrgb8(renderer->render(withChip, s));
    ASSERT_EQ(a.rgb.size(), b.rgb.size());
    size_t differing = 0;
    for (size_t i = 0; i < a.rgb.size(); i += 3)
      differing += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
    EXPECT_EQ(differing, 0u) << backendName(backend) << ": pixels that changed with a chip out of view";
  }
}

TEST(Lighting, TheFloorOfAFixedCameraKeepsItsCheckerWhateverTheGeometry) {
  // The floor's look with no body at all, with the box, and with the box and the far
  // chip: one checker size, fog and occlusion distance (the per-frame bounds differ by
  // a factor of about 50 between the last two).
  const SurfaceMesh box = testing::makeGoldenBox();
  const RenderSettings s = fixedCameraSettings(box);
  const ResolvedLighting l = resolveLighting(s, resolveCameraSettings(s, Bounds{}));
  const std::vector<SurfaceMesh> withChip = {box, farChip(s.camera)};
  const ResolvedLighting m = resolveLighting(s, resolveCameraSettings(s, computeBounds(withChip)));
  EXPECT_EQ(l.checkerSize, m.checkerSize);
  EXPECT_EQ(l.floorFadeStart, m.floorFadeStart);
  EXPECT_EQ(l.floorFadeEnd, m.floorFadeEnd);
  EXPECT_EQ(l.aoDistance, m.aoDistance);
  EXPECT_GT(computeBounds(withChip).radius(), 20.0f * computeBounds(std::span(&box, 1)).radius());
}

}  // namespace
}  // namespace fracture::render
