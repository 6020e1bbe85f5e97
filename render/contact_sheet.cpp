#include "render/contact_sheet.hpp"

#include "render/bitmap_font.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fracture::render {

Rgb8Image composeContactSheet(const std::vector<Rgb8Image>& images, const std::vector<std::string>& labels,
                              const ContactSheetOptions& options) {
  if (images.empty()) throw std::invalid_argument("render: contact sheet needs at least one image");
  if (labels.size() > images.size())
    throw std::invalid_argument("render: contact sheet has more labels than images");
  const int count = int(images.size());
  const int columns = options.columns > 0 ? std::min(options.columns, count)
                                          : int(std::ceil(std::sqrt(double(count))));
  const int rows = (count + columns - 1) / columns;
  const int scale = std::max(1, options.labelScale);
  const int pad = std::max(0, options.padding);
  int cellW = 0, cellH = 0;
  for (const Rgb8Image& image : images) {
    cellW = std::max(cellW, image.width);
    cellH = std::max(cellH, image.height);
  }
  for (const std::string& label : labels) cellW = std::max(cellW, textWidth(label, scale));
  const int labelH = labels.empty() ? 0 : kGlyphHeight * scale + pad;
  const int sheetW = pad + columns * (cellW + pad);
  const int sheetH = pad + rows * (cellH + labelH + pad);

  Rgb8Image sheet(sheetW, sheetH);
  for (int i = 0; i < sheetW * sheetH; ++i) std::copy(options.background.begin(), options.background.end(), &sheet.rgb[3 * size_t(i)]);
  for (int i = 0; i < count; ++i) {
    const Rgb8Image& image = images[size_t(i)];
    const int cellX = pad + (i % columns) * (cellW + pad);
    const int cellY = pad + (i / columns) * (cellH + labelH + pad);
    const int x0 = cellX + (cellW - image.width) / 2, y0 = cellY + (cellH - image.height) / 2;
    for (int y = 0; y < image.height; ++y)
      std::copy_n(image.pixel(0, y), 3 * size_t(image.width), sheet.pixel(x0, y0 + y));
    if (size_t(i) < labels.size()) {
      const std::string& label = labels[size_t(i)];
      drawText(sheet, cellX + (cellW - textWidth(label, scale)) / 2, cellY + cellH + pad / 2, label, scale,
               options.textColor);
    }
  }
  return sheet;
}

}  // namespace fracture::render
