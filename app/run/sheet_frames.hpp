#pragma once
// Which frames a contact sheet shows and how each is labelled: one rule for
// `fracture contact-sheet` (app/cli) and a sweep's sheet (app/sweep), which both
// compose their picture with render/contact_sheet.
#include <string>
#include <vector>

#include "render/png_io.hpp"

namespace fracture::app {

// `count` positions evenly spaced over 0..last, both ends included (count clamped to
// 1..last + 1; a single one is `last`, the outcome). Ascending.
std::vector<int> evenlySpacedFrames(int count, int last);

// "t = 0.250 s" from the frame PNG's "Time" text (app/run/frame_renderer writes it),
// else "frame N".
std::string frameLabel(const render::PngFile& png, int frame);

}  // namespace fracture::app
