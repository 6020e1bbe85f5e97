#pragma once
// PNG files: 8-bit sRGB RGB, written atomically (a temporary file in the same folder,
// fsync, rename) so a crash or a full disk never leaves a half-written frame under
// the final name. tEXt chunks carry metadata (scene, frame, simulated time).

#include "render/image.hpp"

#include <string>
#include <utility>
#include <vector>

namespace fracture::render {

// Key (1-79 Latin-1 characters, no leading/trailing spaces) and value.
using PngText = std::vector<std::pair<std::string, std::string>>;

struct PngFile {
  Rgb8Image image;
  PngText text;  // in file order
};

struct PngWriteOptions {
  // zlib level 0-9. 3 is ~2x faster than the default 6 on 720p frames for ~10% more
  // bytes (libpng at level 6 costs ~24 ms per 1280x720 frame, see docs/design.md, Libraries).
  int compressionLevel = 3;
};

// Throws std::runtime_error("cannot write PNG '<path>': <reason>") when the folder is
// missing or unwritable, the disk is full, or the image/keys are invalid. On failure
// no file exists under `path` that was not there before and no temporary remains.
void writePng(const std::string& path, const Rgb8Image& image, const PngText& text = {},
              const PngWriteOptions& options = {});

// Reads any PNG and converts it to 8-bit RGB (palette expanded, alpha and 16-bit
// depth stripped, grey expanded). Throws std::runtime_error("cannot read PNG
// '<path>': <reason>") for missing, truncated or non-PNG files.
PngFile readPng(const std::string& path);

}  // namespace fracture::render
