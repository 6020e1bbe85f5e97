#pragma once
// Parses the optional `measure:` section of a scene (benchmark problems):
//   measure: {type: axial_frequency, amplitude: 1.0e-4, periods: 3, mode: sine}
// Errors carry file:line:column through MapReader.
#include <optional>

#include "app/scene/probe.hpp"
#include "app/scene/yaml_reader.hpp"

namespace fracture::app {

// Reads `measure` from the scene's top-level mapping (marks it known when absent).
std::optional<ProbeSpec> loadProbe(MapReader& scene);

}  // namespace fracture::app
