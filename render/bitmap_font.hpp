#pragma once
// A tiny built-in 5x7 pixel font (no font library is allowed) for labels on contact
// sheets: digits, upper- and lower-case letters and . , = - + : _ / ( ) % # ' space.
// Unknown characters draw as a hollow box so a missing glyph is noticed.

#include "render/image.hpp"

#include <array>
#include <cstdint>
#include <string_view>

namespace fracture::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;  // one blank column between characters

// 7 rows, bit 4 = leftmost column. Returns false (and the fallback box) if the font
// has no glyph for c.
bool glyphRows(char c, std::array<uint8_t, kGlyphHeight>& rows);

// Width in pixels of `text` drawn at `scale` (each font pixel a scale x scale block).
int textWidth(std::string_view text, int scale);

// Draws text with its top-left corner at (x, y); clipped to the image.
void drawText(Rgb8Image& image, int x, int y, std::string_view text, int scale, const std::array<uint8_t, 3>& color);

}  // namespace fracture::render
