#include "app/run/sheet_frames.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace fracture::app {

std::vector<int> evenlySpacedFrames(int count, int last) {
  const int n = std::max(1, std::min(count, last + 1));
  std::vector<int> frames;
  for (int i = 0; i < n; ++i) frames.push_back(n == 1 ? last : int(static_cast<long long>(i) * last / (n - 1)));
  return frames;
}

std::string frameLabel(const render::PngFile& png, int frame) {
  for (const auto& [key, value] : png.text)
    if (key == "Time") {
      char b[48];
      std::snprintf(b, sizeof b, "t = %.3f s", std::atof(value.c_str()));
      return b;
    }
  return "frame " + std::to_string(frame);
}

}  // namespace fracture::app
