#pragma once
// The least work a parallel pass hands to one task. A pass smaller than this runs on the
// calling thread alone: below a few thousand elements, waking a TBB worker and moving the
// arrays' cache lines between the cores costs more than the second core saves.
// Measured (2026-12-25, quiet machine, `fracture --threads T run COPY --no-render
// --profile --frames 1`, COPY bowl_3.yaml at 50 frames per second, so its first 0.02 s),
// with the grains before (32 blocks, 256 elements, and 512 nodes a task), one thread
// against two: 1.61 s against 2.14 s at 1,916 elements (two threads slower), 1.33 against
// 1.40 s at 3,827, 4.61 against 3.85 s at 11,407, 10.5 against 7.6 s at 20,024. With
// these grains: README, "Threads".
// Every pass that takes them writes per element or per node, and any sum it makes runs
// over fixed chunks of its own, so the grain changes no bit (tests/sim/task_grain_test.cpp).
#include <cstddef>

#include "sim/element_blocks.hpp"

namespace fracture::sim {

struct TaskGrain {
  std::size_t elements = 2048;  ///< elements a task takes at least (element passes)
  std::size_t nodes = 1024;     ///< nodes a task takes at least (node passes)
};

/// The grains every pass in sim/ reads. Process-wide; set it only while no pass runs (the
/// tests shrink it so that their small meshes still run in many tasks).
TaskGrain& taskGrain();

/// taskGrain().elements in blocks of kBlock elements (at least 1).
inline std::size_t blocksPerTask() {
  const std::size_t b = taskGrain().elements / kBlock;
  return b > 0 ? b : 1;
}

}  // namespace fracture::sim
