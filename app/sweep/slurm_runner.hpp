#pragma once
// A sweep on Slurm: the unfinished variants as one job array (`sbatch --array`), each
// task `fracture sweep SWEEP.yaml --task ID` (the same variant runner as the local
// one, so failures and resumes are recorded the same way); optionally the frames of
// every variant rendered afterwards as a second array of `fracture render DIR --frames
// A:B` tasks. sbatch, squeue and the batch script get argument lists; the script is
// fixed text that runs its arguments with the array task id appended.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "app/sweep/sweep_spec.hpp"
#include "app/sweep/variant_run.hpp"

namespace fracture::app {

struct SlurmOptions {
  std::string partition, time, mem;  // passed to sbatch as given (empty: its defaults)
  int cpusPerTask = 0;               // --cpus-per-task (0: sbatch's default)
  bool renderTasks = false;          // a second array renders the frames
  int framesPerRenderTask = 10;
};

// Submits; returns the job ids (the run array, then the render array when asked).
// `taskCommand` is the command line of a task without its id. Throws Error(Input)
// with sbatch's words when it refuses the job (a bad partition, time or memory).
std::vector<std::string> submitSweep(const SweepSpec& sweep, const std::vector<std::size_t>& indices,
                                     const std::vector<std::string>& taskCommand,
                                     const std::vector<std::string>& renderCommand, int renderTasks,
                                     const SlurmOptions& options, std::ostream& out);

// Polls squeue every 2 s until no job of `ids` is queued or running.
void waitForJobs(const std::vector<std::string>& ids, std::ostream& out);

// Render task `id`: variant id / chunks, frames chunk * per to its end (inclusive).
struct RenderChunk {
  std::size_t variant = 0;
  int first = 0, last = 0;
};
int renderChunksPerVariant(int lastFrame, int framesPerTask);
RenderChunk renderChunk(int id, int lastFrame, int framesPerTask);

}  // namespace fracture::app
