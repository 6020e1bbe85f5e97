#include "render/image.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

namespace fracture::render {

float linearToSrgb(float linear) {
  const float c = std::clamp(linear, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgbToLinear(float encoded) {
  const float c = std::clamp(encoded, 0.0f, 1.0f);
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

Rgb8Image toSrgb8(const Image& linear, SrgbConversionStats* stats) {
  Rgb8Image out(linear.width, linear.height);
  size_t nonFinite = 0;
  const size_t pixels = size_t(linear.width) * size_t(linear.height);
  for (size_t i = 0; i < pixels; ++i) {
    const float* in = linear.rgb.data() + 3 * i;
    if (!std::isfinite(in[0]) || !std::isfinite(in[1]) || !std::isfinite(in[2])) {
#ifndef NDEBUG
      throw std::logic_error("render: non-finite pixel at (" + std::to_string(i % size_t(linear.width)) +
                             ", " + std::to_string(i / size_t(linear.width)) + ")");
#endif
      ++nonFinite;
      continue;  // stays black
    }
    for (int c = 0; c < 3; ++c)
      out.rgb[3 * i + c] = uint8_t(std::lround(255.0f * linearToSrgb(in[c])));
  }
  if (stats) {
    stats->nonFinitePixels += nonFinite;
  } else if (nonFinite > 0) {
    std::cerr << "warning: render: " << nonFinite << " non-finite pixels written black\n";
  }
  return out;
}

}  // namespace fracture::render

namespace fracture::render {

Rgb8Image downscale(const Rgb8Image& image, int factor) {
  if (factor <= 1) return image;
  Rgb8Image out(image.width / factor, image.height / factor);
  const float norm = 1.0f / float(factor * factor);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c) {
        float sum = 0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i) sum += srgbToLinear(image.pixel(x * factor + i, y * factor + j)[c] / 255.0f);
        out.pixel(x, y)[c] = static_cast<uint8_t>(std::lround(255.0f * linearToSrgb(sum * norm)));
      }
  return out;
}

}  // namespace fracture::render
