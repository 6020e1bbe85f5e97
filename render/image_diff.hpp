#pragma once
// Image and frame-sequence comparison with the semantics of OpenImageIO's idiff:
//   a pixel "fails" when any channel differs by more than `fail` (in [0,1] units),
//   an image fails when more than `failPercent` % of its pixels fail, or when any
//   channel differs by more than `hardFail`; it warns likewise with warn, warnPercent
//   and hardWarn. Identical images always pass, and so does an image with no more
//   than `allowFailures` failing pixels (warnings then are not counted: idiff 2.4).
//   Images of different sizes are compared over their union, missing pixels black,
//   as idiff 2.4 does (so they fail or warn; idiff's code 3 is for channel counts,
//   and every image here is RGB).
// Exit codes (diffExitCode / printDiffReport) are idiff's: 0 pass, 1 warning,
// 2 failure, 4 file error (missing, unreadable, a frame on one side only); for
// folders, the largest over the frames.

#include "render/image.hpp"

#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

namespace fracture::render {

struct DiffThresholds {
  double fail = 1e-6;         // per-channel error for a pixel to fail, [0,1] units
  double failPercent = 0.0;   // the image fails if more than this % of pixels fail
  double hardFail = std::numeric_limits<double>::infinity();  // any channel above this fails the image
  double warn = 1e-6;         // per-channel error for a pixel to warn
  double warnPercent = 0.0;
  double hardWarn = std::numeric_limits<double>::infinity();  // any channel above this warns
  size_t allowFailures = 0;   // this many failing pixels pass, by any amount
};

struct DiffOptions {
  DiffThresholds thresholds;
  // Where amplified difference pictures go, of every pair that differs: for two files
  // the picture's own path, for two folders a folder (<frame>_diff.png in it, created
  // when needed). Empty (the default): no pictures.
  std::string diffOutput;
  // Multiplier on |A - B| for the picture; 0 = scale so the largest error is white.
  double diffScale = 0.0;
};

struct ImageDiffResult {
  enum class Status { Equal, Pass, Warn, Fail, BadInput };
  Status status = Status::Equal;
  std::string nameA, nameB;   // paths (or labels) of the two images
  std::string error;          // why the input was bad
  int width = 0, height = 0;
  double rmse = 0.0;          // over all channels, [0,1] units
  double psnr = std::numeric_limits<double>::infinity();  // dB, 20 log10(1 / rmse)
  double maxError = 0.0;      // largest channel difference, [0,1] units
  int maxX = -1, maxY = -1, maxChannel = -1;               // where it occurs
  size_t pixelsOverFail = 0, pixelsOverWarn = 0;
  double percentOverFail = 0.0, percentOverWarn = 0.0;
  std::string diffImagePath;  // written picture, or empty
};

struct DiffReport {
  std::vector<ImageDiffResult> images;
};

// Compare two in-memory images.
ImageDiffResult diffImages(const Rgb8Image& a, const Rgb8Image& b, const DiffThresholds& thresholds);

// Amplified |A - B| as a picture (scale 0 = normalize to the largest error).
Rgb8Image diffPicture(const Rgb8Image& a, const Rgb8Image& b, double scale);

// Compare two PNG files, or two folders of PNG frames matched by file name (a frame
// present on one side only is BadInput). Writes diff pictures per options.
DiffReport diffPaths(const std::string& pathA, const std::string& pathB, const DiffOptions& options = {});

// idiff's exit code for one result, and the largest over a report (above).
int diffExitCode(const ImageDiffResult& result);
int diffExitCode(const DiffReport& report);

// Human-readable lines per image and a summary; returns diffExitCode(report).
int printDiffReport(const DiffReport& report, std::ostream& out);

const char* statusName(ImageDiffResult::Status status);

}  // namespace fracture::render
