#include "render/image_diff.hpp"

#include "render/png_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <set>

namespace fracture::render {
namespace fs = std::filesystem;
namespace {

ImageDiffResult badInput(const std::string& a, const std::string& b, const std::string& why) {
  ImageDiffResult r;
  r.status = ImageDiffResult::Status::BadInput;
  r.nameA = a;
  r.nameB = b;
  r.error = why;
  return r;
}

// `picture`: where the amplified difference goes when the pair differs (empty: nowhere).
void compareFiles(const std::string& a, const std::string& b, const std::string& picture, const DiffOptions& options,
                  DiffReport& report) {
  Rgb8Image imageA, imageB;
  try {
    imageA = readPng(a).image;
    imageB = readPng(b).image;
  } catch (const std::exception& e) {
    report.images.push_back(badInput(a, b, e.what()));
    return;
  }
  ImageDiffResult r = diffImages(imageA, imageB, options.thresholds);
  r.nameA = a;
  r.nameB = b;
  using S = ImageDiffResult::Status;
  const bool differs = r.status == S::Pass || r.status == S::Warn || r.status == S::Fail;
  if (differs && !picture.empty()) {
    try {
      if (fs::path(picture).has_parent_path()) fs::create_directories(fs::path(picture).parent_path());
      r.diffImagePath = picture;
      writePng(r.diffImagePath, diffPicture(imageA, imageB, options.diffScale),
               {{"Comment", "amplified |A - B|"}, {"A", a}, {"B", b}});
    } catch (const std::exception& e) {
      r.diffImagePath.clear();
      r.error = "diff picture not written: ";
      r.error.append(e.what());
    }
  }
  report.images.push_back(std::move(r));
}

std::set<std::string> pngNames(const fs::path& folder) {
  std::set<std::string> names;  // sorted, so reports list frames in order
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file() && entry.path().extension() == ".png") names.insert(entry.path().filename().string());
  return names;
}

}  // namespace

const char* statusName(ImageDiffResult::Status status) {
  switch (status) {
    case ImageDiffResult::Status::Equal: return "EQUAL";
    case ImageDiffResult::Status::Pass: return "PASS";
    case ImageDiffResult::Status::Warn: return "WARNING";
    case ImageDiffResult::Status::Fail: return "FAILURE";
    case ImageDiffResult::Status::BadInput: return "ERROR";
  }
  return "?";
}

ImageDiffResult diffImages(const Rgb8Image& a, const Rgb8Image& b, const DiffThresholds& t) {
  ImageDiffResult r;  // names stay empty: diffPaths() fills in the file paths
  // Images of different sizes are compared as idiff 2.4 compares them: over the union
  // of the two, a pixel one of them lacks counting as black; the percentages are of
  // A's pixel count.
  r.width = std::max(a.width, b.width);
  r.height = std::max(a.height, b.height);
  if (a.width != b.width || a.height != b.height) {
    std::string why = "sizes differ: ";  // appended: GCC 12 -Wrestrict false positive on "lit" + string&&
    why.append(std::to_string(a.width)).append("x").append(std::to_string(a.height)).append(" vs ");
    why.append(std::to_string(b.width)).append("x").append(std::to_string(b.height));
    r.error = why.append(", compared over both with missing pixels black (as idiff)");
  }
  auto value = [](const Rgb8Image& image, int x, int y, int c) {
    return x < image.width && y < image.height ? double(image.pixel(x, y)[c]) : 0.0;
  };
  double sumSquares = 0.0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      double pixelMax = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double e = std::abs(value(a, x, y, c) - value(b, x, y, c)) / 255.0;
        sumSquares += e * e;
        pixelMax = std::max(pixelMax, e);
        if (e > r.maxError) {
          r.maxError = e;
          r.maxX = x;
          r.maxY = y;
          r.maxChannel = c;
        }
      }
      if (pixelMax > t.fail) ++r.pixelsOverFail;
      if (pixelMax > t.warn) ++r.pixelsOverWarn;
    }
  const size_t pixels = size_t(a.width) * size_t(a.height), compared = size_t(r.width) * size_t(r.height);
  r.rmse = compared ? std::sqrt(sumSquares / double(3 * compared)) : 0.0;
  r.psnr = r.rmse > 0.0 ? 20.0 * std::log10(1.0 / r.rmse) : std::numeric_limits<double>::infinity();
  r.percentOverFail = pixels ? 100.0 * double(r.pixelsOverFail) / double(pixels) : 0.0;
  r.percentOverWarn = pixels ? 100.0 * double(r.pixelsOverWarn) / double(pixels) : 0.0;
  using S = ImageDiffResult::Status;
  // idiff 2.4's decision, in its order and with its comparisons (counts against a
  // percentage of the pixel count): within allowFailures passes outright, warnings
  // included; then fail; then warn.
  const double n = double(pixels);
  if (r.maxError == 0.0) r.status = S::Equal;
  else if (r.pixelsOverFail <= t.allowFailures) r.status = S::Pass;
  else if (double(r.pixelsOverFail) > t.failPercent / 100.0 * n || r.maxError > t.hardFail) r.status = S::Fail;
  else if (double(r.pixelsOverWarn) > t.warnPercent / 100.0 * n || r.maxError > t.hardWarn) r.status = S::Warn;
  else r.status = S::Pass;
  return r;
}

Rgb8Image diffPicture(const Rgb8Image& a, const Rgb8Image& b, double scale) {
  Rgb8Image out(a.width, a.height);
  if (a.width != b.width || a.height != b.height) return out;
  int largest = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) largest = std::max(largest, std::abs(int(a.rgb[i]) - int(b.rgb[i])));
  const double k = scale > 0.0 ? scale : (largest > 0 ? 255.0 / largest : 1.0);
  for (size_t i = 0; i < a.rgb.size(); ++i)
    out.rgb[i] = uint8_t(std::min(255.0, std::round(k * std::abs(int(a.rgb[i]) - int(b.rgb[i])))));
  return out;
}

DiffReport diffPaths(const std::string& pathA, const std::string& pathB, const DiffOptions& options) {
  DiffReport report;
  std::error_code ec;
  const bool dirA = fs::is_directory(pathA, ec), dirB = fs::is_directory(pathB, ec);
  if (!fs::exists(pathA, ec) || !fs::exists(pathB, ec)) {
    std::string why = "no such file or folder: ";
    why.append(fs::exists(pathA, ec) ? pathB : pathA);
    report.images.push_back(badInput(pathA, pathB, why));
    return report;
  }
  if (dirA != dirB) {
    report.images.push_back(badInput(pathA, pathB, "one path is a folder and the other a file"));
    return report;
  }
  if (!dirA) {
    compareFiles(pathA, pathB, options.diffOutput, options, report);
    return report;
  }
  const std::set<std::string> namesA = pngNames(pathA), namesB = pngNames(pathB);
  std::set<std::string> all = namesA;
  all.insert(namesB.begin(), namesB.end());
  if (all.empty()) report.images.push_back(badInput(pathA, pathB, "no .png files in either folder"));
  for (const std::string& name : all) {
    const std::string a = (fs::path(pathA) / name).string(), b = (fs::path(pathB) / name).string();
    if (!namesA.count(name) || !namesB.count(name))
    {
      std::string why = "frame ";
      why.append(name).append(" missing in ").append(namesA.count(name) ? pathB : pathA);
      report.images.push_back(badInput(a, b, why));
    }
    else
      compareFiles(a, b,
                   options.diffOutput.empty()
                       ? std::string()
                       : (fs::path(options.diffOutput) / (fs::path(name).stem().string() + "_diff.png")).string(),
                   options, report);
  }
  return report;
}

int diffExitCode(const ImageDiffResult& result) {
  switch (result.status) {
    case ImageDiffResult::Status::Equal:
    case ImageDiffResult::Status::Pass: return 0;
    case ImageDiffResult::Status::Warn: return 1;
    case ImageDiffResult::Status::Fail: return 2;
    case ImageDiffResult::Status::BadInput: return 4;
  }
  return 4;
}

int diffExitCode(const DiffReport& report) {
  int code = 0;
  for (const auto& r : report.images) code = std::max(code, diffExitCode(r));
  return code;
}

int printDiffReport(const DiffReport& report, std::ostream& out) {
  size_t counts[5] = {0, 0, 0, 0, 0};
  for (const auto& r : report.images) {
    ++counts[int(r.status)];
    out << statusName(r.status) << "  " << r.nameA << " vs " << r.nameB;
    if (r.status == ImageDiffResult::Status::BadInput) {
      out << ": " << r.error << "\n";
      continue;
    }
    out << "\n  " << r.width << "x" << r.height << std::setprecision(6) << "  RMSE " << r.rmse << "  PSNR ";
    if (std::isinf(r.psnr)) out << "inf"; else out << std::fixed << std::setprecision(2) << r.psnr << std::defaultfloat;
    out << " dB  max error " << std::setprecision(6) << r.maxError;
    if (r.maxX >= 0) out << " @ (" << r.maxX << ", " << r.maxY << ", " << "RGB"[r.maxChannel] << ")";
    out << "\n  " << r.pixelsOverFail << " pixels (" << std::setprecision(4) << r.percentOverFail
        << "%) over the fail threshold, " << r.pixelsOverWarn << " (" << r.percentOverWarn << "%) over warn\n";
    if (!r.diffImagePath.empty()) out << "  difference picture: " << r.diffImagePath << "\n";
    if (!r.error.empty()) out << "  note: " << r.error << "\n";
  }
  out << report.images.size() << " image(s): " << counts[0] << " equal, " << counts[1] << " pass, " << counts[2]
      << " warn, " << counts[3] << " fail, " << counts[4] << " bad input\n";
  return diffExitCode(report);
}

}  // namespace fracture::render
