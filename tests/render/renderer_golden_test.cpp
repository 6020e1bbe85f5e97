// Golden images: the fixed box-on-a-floor scene rendered by each backend, compared with
// tests/golden/*.png. Regenerate after an intended look change with
//   FRACTURE_UPDATE_GOLDEN=1 ./build-render/tests/test_render --gtest_filter='Golden*'
// then look at the new PNGs before committing them.

#include "render/image_diff.hpp"
#include "render/png_io.hpp"
#include "render/renderer.hpp"
#include "render/test_meshes.hpp"
#include "render/render_test_util.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace fracture::render {
namespace {

// Thresholds that let CPU-dependent last bits through but catch real changes:
// - fail 0.02 (5 of 255 codes): Embree picks AVX-512 or AVX2 kernels and llvmpipe
//   compiles shaders for the host CPU, so hit distances differ in the last bits;
//   in smooth regions that moves a pixel by at most 1-2 codes.
// - failPercent 1: a last-bit difference can flip which triangle (or the sky) one
//   sample at a silhouette hits; silhouettes are ~4% of this frame and only a few
//   samples sit on the knife edge, so 1% (69 pixels) is generous for that but far
//   below any change of look (moving the light or a colour touches >20%).
// - hardFail 0.3: one flipped sample of 4 moves a pixel by at most 1/4 of the edge
//   contrast; a broken single pixel (e.g. a NaN written black) exceeds it.
DiffThresholds goldenThresholds() {
  DiffThresholds t;
  t.fail = 0.02;
  t.failPercent = 1.0;
  t.hardFail = 0.3;
  t.warn = 0.5 / 255.0;  // report any change of a code as a warning
  t.warnPercent = 0.0;
  return t;
}

Rgb8Image renderGolden(Backend backend) {
  const SurfaceMesh box = testing::makeGoldenBox();
  auto renderer = makeRenderer(backend);
  RenderSettings settings = testing::smallSettings(96, 72, 8);
  settings.sky.aoSamples = 2;  // 16 occlusion rays per pixel: shadows readable at this size
  return toSrgb8(renderer->render(std::span(&box, 1), settings));
}

void checkGolden(Backend backend) {
  FRACTURE_REQUIRE_BACKEND(backend);
  const std::string name = std::string("box_") + backendName(backend) + ".png";
  const Rgb8Image actual = renderGolden(backend);
  if (testing::updateGoldens()) {
    writePng(testing::goldenPath(name), actual, {{"Comment", "render golden: tests/render/renderer_golden_test.cpp"}});
    GTEST_SKIP() << "rewrote " << testing::goldenPath(name);
  }
  const Rgb8Image expected = readPng(testing::goldenPath(name)).image;
  const ImageDiffResult result = diffImages(actual, expected, goldenThresholds());
  if (diffExitCode(result) >= 2) {  // a failure or bad input
    const auto out = std::filesystem::temp_directory_path() / ("actual_" + name);
    writePng(out.string(), actual);
    std::cerr << "golden mismatch; actual frame written to " << out << "\n";
  }
  EXPECT_NE(result.status, ImageDiffResult::Status::Fail)
      << "max error " << result.maxError << ", " << result.percentOverFail << "% of pixels over 0.02";
  EXPECT_NE(result.status, ImageDiffResult::Status::BadInput) << result.error;
  EXPECT_EQ(result.width, expected.width) << "size differs from the golden image";
  EXPECT_EQ(result.height, expected.height);
}

TEST(GoldenEmbree, BoxOnFloorMatchesReference) { checkGolden(Backend::Embree); }
TEST(GoldenOsMesa, BoxOnFloorMatchesReference) { checkGolden(Backend::OSMesa); }

TEST(GoldenEmbree, OnePixelChangeIsCaught) {
  // Reads the reference only; no renderer needed.
  const Rgb8Image reference = readPng(testing::goldenPath("box_embree.png")).image;
  Rgb8Image changed = reference;
  uint8_t* p = changed.pixel(48, 36);  // a pixel on the box
  for (int c = 0; c < 3; ++c) p[c] = uint8_t(255 - p[c]);
  // Default thresholds (1e-6) fail on any change at all: exactly 1 pixel.
  const ImageDiffResult strict = diffImages(changed, reference, DiffThresholds{});
  EXPECT_EQ(strict.status, ImageDiffResult::Status::Fail);
  EXPECT_EQ(strict.pixelsOverFail, 1u);
  // The golden thresholds catch it too, through hardFail: inverting a mid-grey pixel
  // moves it by well over 0.3.
  const int largest = std::max({std::abs(255 - 2 * int(reference.pixel(48, 36)[0])),
                                std::abs(255 - 2 * int(reference.pixel(48, 36)[1])),
                                std::abs(255 - 2 * int(reference.pixel(48, 36)[2]))});
  ASSERT_GT(largest / 255.0, 0.3) << "test pixel is too close to mid-grey to invert visibly";
  EXPECT_EQ(diffImages(changed, reference, goldenThresholds()).status, ImageDiffResult::Status::Fail);
  // And a 1-code change of one pixel, under the fail threshold, passes (idiff 2.4: no
  // failing pixel, no warning counted) but is reported as a difference, not as equal.
  Rgb8Image nudged = reference;
  nudged.pixel(10, 10)[1] = uint8_t(nudged.pixel(10, 10)[1] < 255 ? nudged.pixel(10, 10)[1] + 1 : 254);
  const ImageDiffResult nudge = diffImages(nudged, reference, goldenThresholds());
  EXPECT_EQ(nudge.status, ImageDiffResult::Status::Pass);
  EXPECT_NEAR(nudge.maxError, 1.0 / 255.0, 1e-12);  // exactly one code, [0,1] units
}

}  // namespace
}  // namespace fracture::render
