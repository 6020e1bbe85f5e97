#include "render/image_diff.hpp"
#include "render/png_io.hpp"
#include "render/render_test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace fracture::render {
namespace {

Rgb8Image flat(int w, int h, uint8_t v) { return Rgb8Image(w, h, v); }

TEST(ImageDiff, EqualImagesExitZero) {
  const ImageDiffResult r = diffImages(flat(10, 10, 100), flat(10, 10, 100), DiffThresholds{});
  EXPECT_EQ(r.status, ImageDiffResult::Status::Equal);
  EXPECT_EQ(r.maxError, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_EQ(diffExitCode(DiffReport{{r}}), 0);
}

TEST(ImageDiff, SlightDifferenceUnderFailPassesAsIdiffDoes) {
  Rgb8Image b = flat(10, 10, 100);
  b.pixel(3, 4)[2] = 102;  // 2 codes in one channel of one pixel
  DiffThresholds t;
  t.fail = 0.01;  // 2.55 codes: 2 codes stay under it
  const ImageDiffResult r = diffImages(flat(10, 10, 100), b, t);
  EXPECT_NE(r.status, ImageDiffResult::Status::Fail);
  EXPECT_NEAR(r.maxError, 2.0 / 255.0, 1e-12);  // exact in [0,1] units
  EXPECT_EQ(r.maxX, 3);
  EXPECT_EQ(r.maxY, 4);
  EXPECT_EQ(r.maxChannel, 2);
  // RMSE over 300 channel values with one error of 2/255.
  EXPECT_NEAR(r.rmse, std::sqrt((2.0 / 255.0) * (2.0 / 255.0) / 300.0), 1e-12);
  // The default fail threshold (1e-6) catches the same change: idiff's failure, 2.
  EXPECT_EQ(diffExitCode(DiffReport{{diffImages(flat(10, 10, 100), b, DiffThresholds{})}}), 2);
  // No pixel over fail: a pass, although the pixel is over warn (default 1e-6), as
  // idiff 2.4 decides (no more failing pixels than allowFailures, 0, passes outright).
  EXPECT_EQ(r.status, ImageDiffResult::Status::Pass);
  EXPECT_EQ(diffExitCode(r), 0);
}

TEST(ImageDiff, VeryDifferentImagesFailWithExitTwo) {
  const ImageDiffResult r = diffImages(flat(10, 10, 0), flat(10, 10, 255), DiffThresholds{});
  EXPECT_EQ(r.status, ImageDiffResult::Status::Fail);
  EXPECT_EQ(r.pixelsOverFail, 100u);
  EXPECT_NEAR(r.percentOverFail, 100.0, 1e-12);
  EXPECT_NEAR(r.psnr, 0.0, 1e-9);  // rmse = 1 exactly
  EXPECT_EQ(diffExitCode(DiffReport{{r}}), 2);
}

TEST(ImageDiff, FailPercentAndHardFailFollowIdiff) {
  Rgb8Image b = flat(10, 10, 100);
  for (int i = 0; i < 10; ++i) b.pixel(i, 0)[0] = 110;  // 10% of pixels off by 10 codes
  DiffThresholds t;
  t.fail = 0.01;
  t.failPercent = 20.0;  // 10% <= 20%: passes
  EXPECT_NE(diffImages(flat(10, 10, 100), b, t).status, ImageDiffResult::Status::Fail);
  t.failPercent = 5.0;  // 10% > 5%: fails
  EXPECT_EQ(diffImages(flat(10, 10, 100), b, t).status, ImageDiffResult::Status::Fail);
  t.failPercent = 20.0;
  t.hardFail = 0.03;  // 10 codes = 0.039 > 0.03: any such pixel fails the image
  EXPECT_EQ(diffImages(flat(10, 10, 100), b, t).status, ImageDiffResult::Status::Fail);
  t.allowFailures = 10;  // ten failing pixels allowed, by any amount
  EXPECT_EQ(diffImages(flat(10, 10, 100), b, t).status, ImageDiffResult::Status::Pass);
}

TEST(ImageDiff, WarnsWhenFailuresAreWithinTheirPercentButWarningsAreNot) {
  Rgb8Image b = flat(10, 10, 100);
  for (int i = 0; i < 10; ++i) b.pixel(i, 0)[0] = 110;  // 10% of pixels off by 10 codes
  DiffThresholds t;
  t.fail = 0.01;
  t.failPercent = 20.0;  // 10 failing pixels, not more than 20: no failure
  const ImageDiffResult r = diffImages(flat(10, 10, 100), b, t);
  EXPECT_EQ(r.status, ImageDiffResult::Status::Warn);  // 10 over warn (1e-6), more than 0%
  EXPECT_EQ(diffExitCode(r), 1);
  t.warnPercent = 10.0;  // not more than 10%: passes
  EXPECT_EQ(diffImages(flat(10, 10, 100), b, t).status, ImageDiffResult::Status::Pass);
  t.hardWarn = 0.03;  // 10/255 = 0.039 over it: warns again
  EXPECT_EQ(diffImages(flat(10, 10, 100), b, t).status, ImageDiffResult::Status::Warn);
}

TEST(ImageDiff, SizesThatDifferAreComparedOverTheUnionAndFileErrorsExitFour) {
  // 10x10 against 10x11 of the same grey: the extra row counts as black in A, 10 of
  // A's 100 pixels (10%) differ by 100/255, as idiff 2.4 reports it.
  const ImageDiffResult sized = diffImages(flat(10, 10, 100), flat(10, 11, 100), DiffThresholds{});
  EXPECT_EQ(sized.status, ImageDiffResult::Status::Fail);
  EXPECT_EQ(sized.pixelsOverFail, 10u);
  EXPECT_NEAR(sized.maxError, 100.0 / 255.0, 1e-12);
  EXPECT_EQ(sized.maxY, 10);
  DiffThresholds loose;
  loose.fail = 0.5;  // no pixel fails: passes outright, warnings not counted (idiff 2.4)
  EXPECT_EQ(diffImages(flat(10, 10, 100), flat(10, 11, 100), loose).status, ImageDiffResult::Status::Pass);
  const auto dir = testing::freshTempDir("diff_bad");
  writePng((dir / "a.png").string(), flat(4, 4, 9));
  writePng((dir / "b.png").string(), flat(5, 4, 9));
  std::ofstream(dir / "junk.png") << "not a png";
  const DiffOptions options;  // no difference pictures unless asked
  EXPECT_EQ(diffExitCode(diffPaths((dir / "a.png").string(), (dir / "b.png").string(), options)), 2);
  EXPECT_EQ(diffExitCode(diffPaths((dir / "a.png").string(), (dir / "missing.png").string(), options)), 4);
  EXPECT_EQ(diffExitCode(diffPaths((dir / "a.png").string(), (dir / "junk.png").string(), options)), 4);
  EXPECT_FALSE(std::filesystem::exists("diff"));
}

TEST(ImageDiff, FoldersAreComparedFrameByFrame) {
  const auto dir = testing::freshTempDir("diff_folders");
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  for (const char* name : {"frame_00000.png", "frame_00001.png"}) {
    writePng((dir / "a" / name).string(), flat(6, 6, 50));
    writePng((dir / "b" / name).string(), flat(6, 6, 50));
  }
  Rgb8Image changed = flat(6, 6, 50);
  changed.pixel(2, 2)[0] = 200;
  writePng((dir / "b" / "frame_00001.png").string(), changed);
  DiffOptions options;
  options.diffOutput = (dir / "diffs").string();
  const DiffReport report = diffPaths((dir / "a").string(), (dir / "b").string(), options);
  ASSERT_EQ(report.images.size(), 2u);
  EXPECT_EQ(report.images[0].status, ImageDiffResult::Status::Equal);
  EXPECT_EQ(report.images[1].status, ImageDiffResult::Status::Fail);
  EXPECT_TRUE(report.images[0].diffImagePath.empty());  // equal pairs get no picture
  ASSERT_FALSE(report.images[1].diffImagePath.empty());
  // Normalized picture: the one differing channel is full white, the rest black.
  const Rgb8Image picture = readPng(report.images[1].diffImagePath).image;
  EXPECT_EQ(picture.pixel(2, 2)[0], 255);
  EXPECT_EQ(picture.pixel(0, 0)[0], 0);
  std::ostringstream text;
  EXPECT_EQ(printDiffReport(report, text), 2);
  EXPECT_NE(text.str().find("FAILURE"), std::string::npos);

  // A frame present on one side only is a file error.
  writePng((dir / "a" / "frame_00002.png").string(), flat(6, 6, 50));
  EXPECT_EQ(diffExitCode(diffPaths((dir / "a").string(), (dir / "b").string(), options)), 4);
}

}  // namespace
}  // namespace fracture::render
