#pragma once
// A grid of images (e.g. chosen frames of a run) composed into one picture, each with
// a text label centred under it ("t = 0.250 s"), for reports and READMEs.

#include "render/image.hpp"

#include <array>
#include <string>
#include <vector>

namespace fracture::render {

struct ContactSheetOptions {
  int columns = 0;      // 0 = about square: ceil(sqrt(count))
  int padding = 8;      // px around and between cells
  int labelScale = 2;   // font pixel size; 2 reads well on 720p frames
  std::array<uint8_t, 3> background{32, 32, 36};
  std::array<uint8_t, 3> textColor{235, 235, 235};
};

// Cells are as large as the largest image; smaller images are centred in theirs.
// labels may be shorter than images (missing labels are blank). Throws
// std::invalid_argument when there are no images or more labels than images.
Rgb8Image composeContactSheet(const std::vector<Rgb8Image>& images, const std::vector<std::string>& labels,
                              const ContactSheetOptions& options = {});

}  // namespace fracture::render
