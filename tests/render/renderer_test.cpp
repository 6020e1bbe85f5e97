#include "render/renderer.hpp"
#include "render/test_meshes.hpp"
#include "render/render_test_util.hpp"

#include <gtest/gtest.h>

namespace fracture::render {
namespace {

TEST(Renderer, ParsesBackendNames) {
  EXPECT_EQ(parseBackend("embree"), Backend::Embree);
  EXPECT_EQ(parseBackend("OSMesa"), Backend::OSMesa);
  EXPECT_THROW(parseBackend("vulkan"), std::invalid_argument);
}

TEST(Renderer, MakeRendererGivesTheBackendOrNamesTheOption) {
  for (Backend backend : {Backend::Embree, Backend::OSMesa}) {
    if (backendAvailable(backend)) {
      EXPECT_EQ(makeRenderer(backend)->backend(), backend);
      continue;
    }
    try {
      makeRenderer(backend);
      ADD_FAILURE() << backendName(backend) << " is not compiled in but makeRenderer succeeded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("FRACTURE_WITH_"), std::string::npos) << e.what();
    }
  }
}

TEST(Renderer, OddSizesAndEmptyScenesRenderEveryPixel) {
  for (Backend backend : testing::availableBackends()) {
    auto renderer = makeRenderer(backend);
    EXPECT_EQ(renderer->backend(), backend);
    // 37 is not a multiple of the 8-ray packet width; 23 not of the tile height.
    RenderSettings s = testing::smallSettings(37, 23, 2);
    const SurfaceMesh box = testing::makeGoldenBox();
    for (size_t meshes : {size_t(0), size_t(1)}) {
      const Image image = renderer->render(std::span(&box, meshes), s);
      ASSERT_EQ(image.width, 37);
      ASSERT_EQ(image.height, 23);
      ASSERT_EQ(image.rgb.size(), size_t(37 * 23 * 3));
      // Every pixel is written: the sky and the floor are never black (darkest
      // default colour is the shadowed floor, ~0.05 linear), so 0.01 separates
      // "written" from "left at zero".
      size_t dark = 0;
      for (int y = 0; y < 23; ++y)
        for (int x = 0; x < 37; ++x) dark += image.pixel(x, y)[1] < 0.01f;
      EXPECT_EQ(dark, 0u) << backendName(backend) << " with " << meshes << " meshes";
    }
  }
}

TEST(Renderer, FractureFacesGetTheirOwnColour) {
  // The golden box's -y face (tagged Fracture) faces the default camera; its pixels
  // must be the Fracture material's orange, not the Outer grey: red well above blue.
  const SurfaceMesh box = testing::makeGoldenBox();
  for (Backend backend : testing::availableBackends()) {
    const Image image = makeRenderer(backend)->render(std::span(&box, 1), testing::smallSettings());
    const float* centre = image.pixel(40, 45);  // on the front face in the golden view
    EXPECT_GT(centre[0], 2.0f * centre[2]) << backendName(backend);  // albedo ratio 0.80 / 0.14
  }
}

}  // namespace
}  // namespace fracture::render

namespace fracture::render {
namespace {

float luminance(const float* rgb) { return 0.2126f * rgb[0] + 0.7152f * rgb[1] + 0.0722f * rgb[2]; }

TEST(Renderer, GlassShowsWhatIsBehindAndCastsNoShadow) {
  // A pale glass ball over the floor, seen from straight above: the floor under its
  // centre must show through, and the sun must still light it.
  SurfaceMesh ball = testing::makeSphere({0, 0, 0.15f}, 0.1f, 3);
  ball.material = 0;
  RenderSettings s = testing::smallSettings(48, 48, 4);
  s.bodyMaterials = {Material{{0.9f, 0.95f, 1.0f}, 0.1f, 0.04f, true}};
  s.camera.mode = CameraSettings::Mode::Manual;
  s.camera.position = {0, 0, 1.0f};
  s.camera.lookAt = {0, 0, 0};
  s.camera.up = {0, 1, 0};
  s.sun.direction = {0, 0, 1};  // overhead: an opaque ball would shadow the floor under it
  s.sky.ambientOcclusion = false;
  for (Backend backend : testing::availableBackends()) {
    auto renderer = makeRenderer(backend);
    const Image withBall = renderer->render(std::span(&ball, 1), s);
    const Image floorOnly = renderer->render(std::span(&ball, 0), s);
    const float ratio = luminance(withBall.pixel(24, 24)) / luminance(floorOnly.pixel(24, 24));
    // Two crossings at normal incidence transmit ((1 - 0.04) x ~0.97 tint)^2 ~ 0.87
    // and reflect ~0.04 of the sky; a shadowed floor would drop to ~0.3 (sky only).
    EXPECT_GT(ratio, 0.7f) << backendName(backend);
    EXPECT_LT(ratio, 1.05f) << backendName(backend);
  }
}

}  // namespace
}  // namespace fracture::render

namespace fracture::render {
namespace {

TEST(Renderer, ReusedRendererMatchesFreshOneAfterResize) {
  // A renderer keeps buffers between frames (OSMesa: framebuffers sized to the last
  // frame); changing size must not leak state into the next image.
  const SurfaceMesh box = testing::makeGoldenBox();
  for (Backend backend : testing::availableBackends()) {
    auto reused = makeRenderer(backend);
    reused->render(std::span(&box, 1), testing::smallSettings(64, 40, 1));
    const Image second = reused->render(std::span(&box, 1), testing::smallSettings(40, 30, 4));
    const Image fresh = makeRenderer(backend)->render(std::span(&box, 1), testing::smallSettings(40, 30, 4));
    ASSERT_EQ(second.rgb.size(), fresh.rgb.size());
    // Bit-identical: both backends are deterministic for equal input.
    EXPECT_TRUE(second.rgb == fresh.rgb) << backendName(backend);
  }
}

}  // namespace
}  // namespace fracture::render
