#pragma once
// The grain of the per-step parallel passes: a pass of at most this much work runs on the
// calling thread alone, a larger one splits into tasks of between about half a grain and
// a grain (TBB's blocked_range halves a range while it is larger than its grain). Below a
// few thousand elements, waking a TBB worker and moving the arrays' cache lines between
// the cores costs more than the second core saves.
// Read by the force pass and its gather, the fracture screen, the decomposition and the
// per-node eigenvalues, the damping operator's prepare and apply, the preconditioner,
// and the ground's chunks (collide/ground_contact.cpp). Passes that run only at remeshes
// or list rebuilds, fragment contact's (512 pairs or elements a chunk), and the
// fixed-chunk sums keep their own sizes.
// Measured (2026-12-25, quiet machine, `fracture --threads T run COPY --no-render
// --profile --frames 1`, COPY bowl_3.yaml at 50 frames per second, so its first 0.02 s),
// with the grains before (256 elements; 512 nodes, 1,024 for the force pass's gather and
// the preconditioner; the ground's chunks 1,024 elements), one thread against two: 1.61 s
// against 2.14 s at 1,916 elements (two threads slower), 1.33 against 1.40 s at 3,827,
// 4.61 against 3.85 s at 11,407, 10.5 against 7.6 s at 20,024. With these grains:
// README, "Threads".
// Every pass that takes them writes per element or per node, and any sum it makes runs
// over fixed chunks of its own, so the grain changes no bit (tests/sim/task_grain_test.cpp,
// tests/collide/ground_contact_test.cpp).
#include <cstddef>

#include "sim/element_blocks.hpp"

namespace fracture::sim {

struct TaskGrain {
  std::size_t elements = 2048;  ///< an element pass's grain
  std::size_t nodes = 1024;     ///< a node pass's grain
};

/// The grains the passes above read. Process-wide; set it only while no pass runs (the
/// tests shrink it so that their small meshes still split into tasks).
TaskGrain& taskGrain();

/// The grains as the passes take them, at least 1: elements, nodes, and elements in
/// blocks of kBlock.
inline std::size_t elementsPerTask() { return taskGrain().elements > 0 ? taskGrain().elements : 1; }
inline std::size_t nodesPerTask() { return taskGrain().nodes > 0 ? taskGrain().nodes : 1; }
inline std::size_t blocksPerTask() {
  const std::size_t b = taskGrain().elements / kBlock;
  return b > 0 ? b : 1;
}

}  // namespace fracture::sim
