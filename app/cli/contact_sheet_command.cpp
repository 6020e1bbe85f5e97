#include <algorithm>
#include <filesystem>
#include <iostream>
#include <regex>

#include "app/cli/commands.hpp"
#include "app/run/sheet_frames.hpp"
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
  fs::directory_iterator entries(o.folder, ec);
  if (ec) throw inputError(o.folder + ": cannot read the folder: " + ec.message());
  for (const auto& entry : entries) {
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
    for (int i : evenlySpacedFrames(o.count, int(frames.size()) - 1)) chosen.push_back(frames[std::size_t(i)]);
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
    images.push_back(render::downscale(png.image, o.downscale));
    labels.push_back(frameLabel(png, frame));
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
