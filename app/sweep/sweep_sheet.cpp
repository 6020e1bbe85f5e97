#include "app/sweep/sweep_sheet.hpp"

#include <algorithm>
#include <filesystem>
#include <optional>

#include "app/run/frame_output.hpp"
#include "app/run/sheet_frames.hpp"
#include "render/contact_sheet.hpp"
#include "render/png_io.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

namespace {

std::optional<render::PngFile> readFrame(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  try {
    return render::readPng(path);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// "bowl_1 toughness=52.9": the name and each key's last part with its value.
std::string variantLabel(const SweepSpec& sweep, const SweepVariant& v) {
  std::string label = v.name;
  for (const auto& [key, value] : v.values) label += " " + key.substr(key.rfind('.') + 1) + "=" + value;
  return label;
}

}  // namespace

bool writeSweepSheet(const SweepSpec& sweep, const VariantRunOptions& run, const SweepSheetOptions& o,
                     std::ostream& out) {
  if (sweep.variants.empty()) return false;
  const int last = plannedFrames(sweep.variants.front(), run);
  const std::vector<int> frames = evenlySpacedFrames(o.frames, last);
  std::vector<render::Rgb8Image> images;
  std::vector<std::string> labels;
  int width = 0, height = 0, found = 0;
  for (const SweepVariant& v : sweep.variants)
    for (std::size_t c = 0; c < frames.size(); ++c) {
      const std::optional<render::PngFile> png = readFrame(framePath(sweep.runFolder(v), frames[c], "png"));
      if (png) {
        images.push_back(render::downscale(png->image, o.downscale));
        width = std::max(width, images.back().width);
        height = std::max(height, images.back().height);
        ++found;
      } else {
        images.emplace_back();  // sized below, once a frame's size is known
      }
      const std::string when = png ? frameLabel(*png, frames[c]) : "no frame " + std::to_string(frames[c]);
      labels.push_back(c == 0 ? variantLabel(sweep, v) + (png ? "" : " (no frame)") : when);
    }
  if (found == 0) {
    out << "no rendered frames in " << sweep.output << ": no contact sheet (was the sweep run with --no-render?)\n";
    return false;
  }
  for (render::Rgb8Image& image : images)
    if (image.width == 0) image = render::Rgb8Image(width, height, 0);
  render::ContactSheetOptions options;
  options.columns = int(frames.size());
  const std::string path = (fs::path(sweep.output) / "contact_sheet.png").string();
  try {
    render::writePng(path, render::composeContactSheet(images, labels, options));
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Output, e.what());
  }
  out << "wrote " << path << " (" << sweep.variants.size() << " rows of " << frames.size() << " frames)\n";
  return true;
}

}  // namespace fracture::app
