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

TEST(Renderer, OddSizesAndEmptyScenesRenderEveryPixel) {
  for (Backend backend : {Backend::Embree, Backend::OSMesa}) {
    if (!backendAvailable(backend)) continue;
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
  for (Backend backend : {Backend::Embree, Backend::OSMesa}) {
    const Image image = makeRenderer(backend)->render(std::span(&box, 1), testing::smallSettings());
    const float* centre = image.pixel(40, 45);  // on the front face in the golden view
    EXPECT_GT(centre[0], 2.0f * centre[2]) << backendName(backend);  // albedo ratio 0.80 / 0.14
  }
}

}  // namespace
}  // namespace fracture::render
