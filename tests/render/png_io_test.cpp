#include "render/png_io.hpp"
#include "render/render_test_util.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace fracture::render {
namespace {

Rgb8Image gradient(int w, int h) {
  Rgb8Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.pixel(x, y);
      p[0] = uint8_t(x * 255 / (w - 1));
      p[1] = uint8_t(y * 255 / (h - 1));
      p[2] = uint8_t((x * 7 + y * 13) % 256);
    }
  return image;
}

TEST(PngIo, RoundTripKeepsPixelsAndText) {
  const auto dir = testing::freshTempDir("png_roundtrip");
  const std::string path = (dir / "frame_00003.png").string();
  const Rgb8Image image = gradient(37, 21);  // odd sizes catch row-stride mistakes
  const PngText text = {{"Scene", "bowl_drop"}, {"Frame", "3"}, {"SimulatedTime", "0.125000 s"}};
  writePng(path, image, text);
  const PngFile back = readPng(path);
  // PNG is lossless: every byte must come back.
  EXPECT_EQ(back.image.width, 37);
  EXPECT_EQ(back.image.height, 21);
  EXPECT_TRUE(back.image == image);
  EXPECT_EQ(back.text, text);
}

TEST(PngIo, NonAsciiTextGoesIntoUtf8ITxtChunks) {
  const auto dir = testing::freshTempDir("png_itxt");
  const std::string path = (dir / "f.png").string();
  const std::string name = "Br\xC3\xBC" "che \xE7\xA0\xB4\xE8\xA3\x82";  // "Brüche 破裂" in UTF-8
  writePng(path, gradient(4, 4), {{"Scene", name}, {"Frame", "0"}});
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // One iTXt chunk (the UTF-8 name), one tEXt (the ASCII frame number), and the text
  // comes back byte for byte.
  EXPECT_NE(bytes.find("iTXtScene"), std::string::npos);
  EXPECT_EQ(bytes.find("tEXtScene"), std::string::npos);
  EXPECT_NE(bytes.find("tEXtFrame"), std::string::npos);
  const PngText expected = {{"Scene", name}, {"Frame", "0"}};
  EXPECT_EQ(readPng(path).text, expected);
}

TEST(PngIo, AtomicWriteLeavesNoTemporary) {
  const auto dir = testing::freshTempDir("png_atomic");
  const std::string path = (dir / "frame.png").string();
  writePng(path, gradient(8, 8));
  writePng(path, gradient(16, 4));  // overwrite in place through rename
  size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "frame.png");
  }
  EXPECT_EQ(entries, 1u);  // exactly the target, no ".frame.png.tmp*" left
  EXPECT_EQ(readPng(path).image.width, 16);  // the second write won
}

TEST(PngIo, UnwritableFolderNamesThePath) {
  const auto dir = testing::freshTempDir("png_unwritable");
  // A regular file as parent folder fails even for root (ENOTDIR), unlike chmod.
  std::ofstream(dir / "not_a_folder") << "x";
  const std::string path = (dir / "not_a_folder" / "frame.png").string();
  try {
    writePng(path, gradient(4, 4));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  const std::string missing = (dir / "no_such_folder" / "frame.png").string();
  EXPECT_THROW(writePng(missing, gradient(4, 4)), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(missing));
}

TEST(PngIo, BadFilesGiveErrorsNamingThePath) {
  const auto dir = testing::freshTempDir("png_bad");
  const std::string good = (dir / "good.png").string();
  writePng(good, gradient(64, 64));
  const auto size = std::filesystem::file_size(good);
  // Truncated: the first half of a valid file.
  std::string bytes(size, '\0');
  std::ifstream(good, std::ios::binary).read(bytes.data(), std::streamsize(size));
  const std::string truncated = (dir / "truncated.png").string();
  std::ofstream(truncated, std::ios::binary).write(bytes.data(), std::streamsize(size / 2));
  const std::string text = (dir / "text.png").string();
  std::ofstream(text) << "not a png at all";
  for (const std::string& path : {truncated, text, (dir / "missing.png").string()}) {
    try {
      readPng(path);
      FAIL() << "expected an error for " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(PngIo, InvalidImageIsRejectedBeforeTouchingDisk) {
  const auto dir = testing::freshTempDir("png_invalid");
  const std::string path = (dir / "empty.png").string();
  EXPECT_THROW(writePng(path, Rgb8Image{}), std::runtime_error);
  EXPECT_THROW(writePng(path, gradient(4, 4), {{"", "empty key"}}), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace fracture::render
