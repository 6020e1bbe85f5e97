// The same frame renders to the same bits: twice in a row, and for 1 or 2 threads.
// Also: a NaN vertex never reaches the image.

#include "render/renderer.hpp"
#include "render/test_meshes.hpp"
#include "render/render_test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

namespace fracture::render {
namespace {

std::vector<SurfaceMesh> scene() {
  return {testing::makeGoldenBox(), testing::makeSphere({0.22f, 0.12f, 0.07f}, 0.07f, 2)};
}

bool sameBits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height &&
         std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

TEST(Determinism, SameFrameTwiceGivesIdenticalBytes) {
  const auto meshes = scene();
  for (Backend backend : testing::availableBackends()) {
    auto renderer = makeRenderer(backend);
    const Image first = renderer->render(meshes, testing::smallSettings());
    const Image second = renderer->render(meshes, testing::smallSettings());
    // Bit-identical floats, so identical PNG bytes too: no tolerance by design.
    EXPECT_TRUE(sameBits(first, second)) << backendName(backend);
    EXPECT_TRUE(toSrgb8(first) == toSrgb8(second)) << backendName(backend);
  }
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalBytes) {
  FRACTURE_REQUIRE_BACKEND(Backend::Embree);
  const auto meshes = scene();
  Image one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = makeRenderer(Backend::Embree)->render(meshes, testing::smallSettings());
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = makeRenderer(Backend::Embree)->render(meshes, testing::smallSettings());
  }
  EXPECT_TRUE(sameBits(one, two));  // per-pixel seeds: threads cannot change a bit
}

TEST(NonFinite, NanVertexIsSkippedAndCounted) {
  std::vector<SurfaceMesh> meshes = scene();
  meshes[0].positions[0].x() = std::numeric_limits<float>::quiet_NaN();
  size_t usingVertex0 = 0;
  for (const auto& tri : meshes[0].triangles) usingVertex0 += (tri[0] == 0 || tri[1] == 0 || tri[2] == 0);
  ASSERT_GT(usingVertex0, 0u);
  for (Backend backend : testing::availableBackends()) {
    auto renderer = makeRenderer(backend);
    const Image image = renderer->render(meshes, testing::smallSettings());
    size_t nonFinite = 0;
    for (float v : image.rgb) nonFinite += !std::isfinite(v);
    EXPECT_EQ(nonFinite, 0u) << backendName(backend);
    EXPECT_EQ(renderer->lastStats().nonFiniteTriangles, usingVertex0) << backendName(backend);
    EXPECT_EQ(renderer->lastStats().trianglesDrawn,
              meshes[0].triangles.size() + meshes[1].triangles.size() - usingVertex0);
  }
}

TEST(NonFinite, SrgbConversionNeverWritesNan) {
  Image image(2, 1);
  image.rgb = {std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.5f, 2.0f, -1.0f, 0.5f};
#ifdef NDEBUG
  SrgbConversionStats stats;
  const Rgb8Image out = toSrgb8(image, &stats);
  EXPECT_EQ(stats.nonFinitePixels, 1u);
  EXPECT_EQ(out.pixel(0, 0)[0], 0);  // the bad pixel is black
  EXPECT_EQ(out.pixel(0, 0)[1], 0);
  EXPECT_EQ(out.pixel(1, 0)[0], 255);  // out-of-range values clamp
  EXPECT_EQ(out.pixel(1, 0)[1], 0);
  EXPECT_EQ(out.pixel(1, 0)[2], 188);  // sRGB(0.5) = 0.7354 -> 187.5 -> 188
#else
  EXPECT_THROW(toSrgb8(image), std::logic_error);  // debug builds stop at the first one
#endif
}

TEST(NonFinite, MalformedMeshIsAnError) {
  FRACTURE_REQUIRE_BACKEND(Backend::Embree);
  SurfaceMesh mesh = testing::makeGoldenBox();
  mesh.triangles[3][1] = 99;  // no such vertex: a caller bug, not physics
  auto renderer = makeRenderer(Backend::Embree);
  EXPECT_THROW(renderer->render(std::span(&mesh, 1), testing::smallSettings()), std::invalid_argument);
  mesh = testing::makeGoldenBox();
  mesh.tags.pop_back();
  EXPECT_THROW(renderer->render(std::span(&mesh, 1), testing::smallSettings()), std::invalid_argument);
}

}  // namespace
}  // namespace fracture::render
