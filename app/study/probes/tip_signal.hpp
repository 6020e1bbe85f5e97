#pragma once
// The probed body's tip displacement over time, and its oscillation frequency from the
// zero crossings: what the axial-frequency and cantilever probes measure.
#include <cstddef>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::app {

struct TipSignal {
  std::vector<double> times, values;
};

// Mean displacement of `nodes` along `axis` (world - material).
double meanDisplacement(const sim::TetMesh& m, const std::vector<std::size_t>& nodes, int axis);

// Zero crossings of (value - offset), linearly interpolated between samples.
std::vector<double> crossingsOf(const TipSignal& s, double offset);

// Mean of the crossings' spacing: a crossing every half period. NaN under three crossings.
double crossingFrequency(const std::vector<double>& crossings);

}  // namespace fracture::app
