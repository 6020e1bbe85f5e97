#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <regex>

#include "app/cli/commands.hpp"
#include "render/contact_sheet.hpp"
#include "render/png_io.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

int contactSheetCommand(const ContactSheetCommandOptions& o) {
  std::error_code ec;
  if (!fs::is_directory(o.folder, ec)) throw inputError(o.folder + ": not a folder of frames");
  std::vector<std::pair<int, fs::path>> frames;
  const std::regex name("frame_([0-9]{5})\\.png");
  for (const auto& entry : fs::directory_iterator(o.folder)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (std::regex_match(file, m, name)) frames.push_back({std::stoi(m[1]), entry.path()});
  }
  std::sort(frames.begin(), frames.end());
  if (frames.empty()) throw inputError(o.folder + ": no frame_NNNNN.png files (was the run made with --no-render?)");
  std::vector<std::pair<int, fs::path>> chosen;
  if (!o.frames.empty()) {
    for (int f : o.frames) {
      const auto it = std::find_if(frames.begin(), frames.end(), [&](const auto& p) { return p.first == f; });
      if (it == frames.end()) throw inputError(o.folder + ": there is no frame " + std::to_string(f));
      chosen.push_back(*it);
    }
  } else {
    const int n = std::min<int>(std::max(o.count, 1), int(frames.size()));
    for (int i = 0; i < n; ++i) chosen.push_back(frames[n == 1 ? 0 : std::size_t(i) * (frames.size() - 1) / (n - 1)]);
  }
  std::vector<render::Rgb8Image> images;
  std::vector<std::string> labels;
  for (const auto& [frame, path] : chosen) {
    render::PngFile png;
    try {
      png = render::readPng(path.string());
    } catch (const std::exception& e) {
      throw inputError(e.what());
    }
    std::string label = "frame " + std::to_string(frame);
    for (const auto& [key, value] : png.text)
      if (key == "Time") {
        char b[48];
        std::snprintf(b, sizeof b, "t = %.3f s", std::atof(value.c_str()));
        label = b;
      }
    images.push_back(render::downscale(png.image, o.downscale));
    labels.push_back(label);
  }
  render::ContactSheetOptions options;
  options.columns = o.columns;
  const std::string out = o.output.empty() ? (fs::path(o.folder) / "contact_sheet.png").string() : o.output;
  try {
    render::writePng(out, render::composeContactSheet(images, labels, options));
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Output, e.what());
  }
  std::cerr << "wrote " << out << " (" << images.size() << " frames)\n";
  return 0;
}

}  // namespace fracture::app
