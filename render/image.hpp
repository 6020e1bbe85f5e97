#pragma once
// Image buffers: linear-light float RGB (what renderers produce) and 8-bit sRGB RGB
// (what PNG files, the diff and contact sheets use).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace fracture::render {

// Linear RGB, row-major, top row first, 3 floats per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, 0.0f) {}
  float* pixel(int x, int y) { return rgb.data() + (size_t(y) * size_t(width) + size_t(x)) * 3; }
  const float* pixel(int x, int y) const { return rgb.data() + (size_t(y) * size_t(width) + size_t(x)) * 3; }
};

// sRGB-encoded 8-bit RGB, row-major, top row first, 3 bytes per pixel.
struct Rgb8Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;

  Rgb8Image() = default;
  Rgb8Image(int w, int h, uint8_t fill = 0) : width(w), height(h), rgb(size_t(w) * size_t(h) * 3, fill) {}
  uint8_t* pixel(int x, int y) { return rgb.data() + (size_t(y) * size_t(width) + size_t(x)) * 3; }
  const uint8_t* pixel(int x, int y) const { return rgb.data() + (size_t(y) * size_t(width) + size_t(x)) * 3; }
  bool operator==(const Rgb8Image&) const = default;
};

struct SrgbConversionStats {
  size_t nonFinitePixels = 0;  // pixels with a NaN or inf channel, written black
};

// Linear value -> sRGB transfer curve (IEC 61966-2-1), input clamped to [0, 1].
float linearToSrgb(float linear);
float srgbToLinear(float encoded);

// Clamps to [0, 1] and encodes. Non-finite channels mean a renderer bug or a NaN mesh
// that slipped through, so policy is: debug builds (no NDEBUG) throw std::logic_error
// to stop at the first one; release builds write the pixel black and count it in
// `stats` (or, if stats is null, print one warning line to stderr per image) so a long
// run still produces frames.
Rgb8Image toSrgb8(const Image& linear, SrgbConversionStats* stats = nullptr);

// Shrinks by an integer factor, averaging each factor x factor block in linear light
// (averaging sRGB codes would darken edges). Partial blocks at the border are dropped.
Rgb8Image downscale(const Rgb8Image& image, int factor);

}  // namespace fracture::render
