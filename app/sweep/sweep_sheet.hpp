#pragma once
// One picture of a sweep: a row per variant, the same evenly spaced frames in every
// row (render/contact_sheet), the first cell labelled with the variant's name and
// values, the others with their time. A frame a variant lacks (it failed, or is not
// rendered yet) is a blank cell labelled so.
#include <ostream>
#include <string>

#include "app/sweep/sweep_spec.hpp"
#include "app/sweep/variant_run.hpp"

namespace fracture::app {

struct SweepSheetOptions {
  int frames = 6;     // pictures per row
  int downscale = 2;  // shrink each frame by this factor
};

// Writes DIR/contact_sheet.png; returns false (and writes nothing) when no variant has
// a rendered frame.
bool writeSweepSheet(const SweepSpec& sweep, const VariantRunOptions& run, const SweepSheetOptions& options,
                     std::ostream& out);

}  // namespace fracture::app
