#include "render/bitmap_font.hpp"
#include "render/contact_sheet.hpp"

#include <gtest/gtest.h>

#include <set>

namespace fracture::render {
namespace {

size_t inkPixels(const Rgb8Image& image, int x0, int y0, int x1, int y1, const std::array<uint8_t, 3>& color) {
  size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      n += std::equal(color.begin(), color.end(), image.pixel(x, y));
  return n;
}

size_t glyphInk(std::string_view text) {
  size_t n = 0;
  for (char c : text) {
    std::array<uint8_t, kGlyphHeight> rows{};
    glyphRows(c, rows);
    for (uint8_t r : rows) n += size_t(__builtin_popcount(r));
  }
  return n;
}

TEST(BitmapFont, HasEveryCharacterLabelsNeed) {
  const std::string needed = "0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ.= -:_";
  std::set<std::array<uint8_t, kGlyphHeight>> shapes;
  for (char c : needed) {
    std::array<uint8_t, kGlyphHeight> rows{};
    EXPECT_TRUE(glyphRows(c, rows)) << "no glyph for '" << c << "'";
    shapes.insert(rows);
  }
  // Every glyph is distinct (a copy-paste slip would make two letters look the same).
  EXPECT_EQ(shapes.size(), needed.size());
  std::array<uint8_t, kGlyphHeight> rows{};
  EXPECT_FALSE(glyphRows('\x01', rows));  // unknown characters are reported
}

TEST(ContactSheet, LaysOutGridWithLabels) {
  const std::vector<Rgb8Image> images(3, Rgb8Image(40, 30, 200));
  const std::vector<std::string> labels = {"t = 0.000 s", "t = 0.250 s", "t = 0.500 s"};
  ContactSheetOptions options;  // 2 columns for 3 images, padding 8, label scale 2
  const Rgb8Image sheet = composeContactSheet(images, labels, options);
  // The label text is 11 * 6 - 1 = 65 font pixels = 130 px at scale 2: cells widen to it.
  const int cellW = 130, cellH = 30, labelH = 7 * 2 + 8;
  EXPECT_EQ(sheet.width, 8 + 2 * (cellW + 8));
  EXPECT_EQ(sheet.height, 8 + 2 * (cellH + labelH + 8));
  // The second image sits in column 1, centred in its cell.
  const int x1 = 8 + (cellW + 8) + (cellW - 40) / 2;
  EXPECT_EQ(sheet.pixel(x1, 8)[0], 200);
  EXPECT_EQ(sheet.pixel(x1 - 1, 8)[0], options.background[0]);
  // Under each image exactly the glyphs' ink is drawn, each font pixel as 2x2.
  for (int i = 0; i < 3; ++i) {
    const int cx = 8 + (i % 2) * (cellW + 8), cy = 8 + (i / 2) * (cellH + labelH + 8);
    EXPECT_EQ(inkPixels(sheet, cx, cy + cellH, cx + cellW, cy + cellH + labelH, options.textColor),
              4 * glyphInk(labels[size_t(i)]));
  }
}

TEST(ContactSheet, RejectsBadArguments) {
  EXPECT_THROW(composeContactSheet({}, {}), std::invalid_argument);
  EXPECT_THROW(composeContactSheet({Rgb8Image(2, 2)}, {"a", "b"}), std::invalid_argument);
}

}  // namespace
}  // namespace fracture::render
