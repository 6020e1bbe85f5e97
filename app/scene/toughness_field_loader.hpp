#pragma once
// A material's `toughness_field:` (sim/toughness_field.hpp), read with the scene's
// errors:
//   toughness_field:
//     spread: 0.2               # coefficient of variation of a lognormal factor (mean 1)
//     correlation_length: 0.02  # m, required with spread
//     seed: 7                   # whole number; the same seed gives the same field
//     weak_planes:              # bands where the toughness is multiplied by factor
//       - {point: [0, 0, 0.1], normal: [0, 0, 1], width: 0.005, factor: 0.5}
//     polylines:                # bands within width / 2 of a bent line (its nearest segment)
//       - {points: [[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0]], width: 0.005, factor: 0.5}
//     boxes:                    # axis-aligned; inside several, the first listed wins
//       - {min: [0, 0, 0], max: [0.1, 0.1, 0.1], factor: 0.3}
//     surface_factor:           # factors painted on a surface's vertices
//       {path: mask.ply, property: factor, scale: 1}   # ASCII PLY, relative to the scene
// Positions are in the material frame (the world frame at t = 0, after placement).
// A factor <= 0 anywhere is an error naming the file and line (the scene's, or the PLY's).
#include <memory>

#include "app/scene/yaml_reader.hpp"
#include "sim/toughness_field.hpp"

namespace fracture::app {

// Null when the material has no `toughness_field` key.
std::shared_ptr<const sim::ToughnessField> readToughnessField(MapReader& material);

}  // namespace fracture::app
