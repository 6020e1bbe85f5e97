// app/run/sheet_frames: the frames `fracture contact-sheet` and a sweep's sheet pick,
// and their labels.
#include <gtest/gtest.h>

#include "app/run/sheet_frames.hpp"

using namespace fracture;

TEST(SheetFrames, EvenlySpacedIncludeBothEnds) {
  EXPECT_EQ(app::evenlySpacedFrames(6, 10), (std::vector<int>{0, 2, 4, 6, 8, 10}));
  // Rounded down between the ends: 0, 10/3, 20/3, 10.
  EXPECT_EQ(app::evenlySpacedFrames(4, 10), (std::vector<int>{0, 3, 6, 10}));
}

TEST(SheetFrames, CountIsClampedToTheFramesThereAre) {
  EXPECT_EQ(app::evenlySpacedFrames(12, 3), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(app::evenlySpacedFrames(5, 0), (std::vector<int>{0}));
  EXPECT_EQ(app::evenlySpacedFrames(0, 4), (std::vector<int>{4}));
}

TEST(SheetFrames, OneFrameIsTheLast) { EXPECT_EQ(app::evenlySpacedFrames(1, 7), (std::vector<int>{7})); }

TEST(SheetFrames, LabelIsTheFramesTimeElseItsNumber) {
  render::PngFile png;
  EXPECT_EQ(app::frameLabel(png, 4), "frame 4");
  png.text = {{"Frame", "4"}, {"Time", "0.25"}};
  EXPECT_EQ(app::frameLabel(png, 4), "t = 0.250 s");
}
