#pragma once
// Runs variants of a sweep as `fracture run` children, up to `jobs` at once, each from
// its checkpoint when it has one. A variant that fails is recorded (exit code and
// message in its status file) and the others go on. SIGINT/SIGTERM stops the children
// (each writes a checkpoint) and throws Error(Interrupted) once they have gone, so the
// same sweep run again finishes only what is unfinished.
#include <cstddef>
#include <ostream>
#include <vector>

#include "app/sweep/variant_run.hpp"

namespace fracture::app {

// Returns the exit codes, one per index, in the order given.
std::vector<int> runVariants(const SweepSpec& sweep, const std::vector<std::size_t>& indices,
                             const VariantRunOptions& options, int jobs, std::ostream& out);

}  // namespace fracture::app
