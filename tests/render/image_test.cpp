// render/image.hpp's downscale, the thumbnails for contact sheets: block averages in linear light.
#include <gtest/gtest.h>

#include <cmath>

#include "render/image.hpp"

using namespace fracture::render;

TEST(Downscale, AveragesBlocksInLinearLight) {
  Rgb8Image checker(4, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x)
      for (int c = 0; c < 3; ++c) checker.pixel(x, y)[c] = ((x + y) % 2) ? 255 : 0;
  const Rgb8Image half = downscale(checker, 2);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 1);
  // Half white, half black is linear 0.5, sRGB-encoded 0.7354 -> code 188 (an sRGB
  // average would give 128); one code of rounding allowed.
  EXPECT_NEAR(half.pixel(0, 0)[0], 188, 1);
  EXPECT_NEAR(half.pixel(1, 0)[2], 188, 1);
}

TEST(Downscale, FactorOneIsIdentity) {
  Rgb8Image img(3, 3, 77);
  EXPECT_TRUE(downscale(img, 1) == img);
}
