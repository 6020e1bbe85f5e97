#pragma once
// `fracture sweep SWEEP.yaml`: expand a sweep file (app/sweep/sweep_spec.hpp) into one
// scene per variant, run the unfinished ones here (up to --jobs at once) or on Slurm
// as one job array, then gather one table and one contact sheet (a row per variant).
#include <string>

namespace CLI {
class App;
}

namespace fracture::app {

struct SweepOptions {
  std::string sweep;           // the sweep file
  std::string output;          // overrides the sweep's output folder
  std::string runner = "local";  // local or slurm
  int jobs = 0;                // local: variants at once (0: the core count)
  int frames = -1;             // --frames for every variant
  bool render = true;
  int checkpointEvery = 1;
  int sheetFrames = 6;         // pictures per row of the contact sheet
  bool gatherOnly = false;     // only gather the table and sheet of what has run
  bool wait = true;            // slurm: wait for the jobs, then gather
  std::string partition, time, mem;
  int cpusPerTask = 0;
  bool renderTasks = false;    // slurm: render frames as array tasks of `fracture render`
  int framesPerTask = 10;
  int task = -1;               // run this one variant (a Slurm array task)
  int renderTask = -1;         // render this one chunk of frames (a Slurm array task)
};

// Adds the `sweep` subcommand and its options to the command line.
CLI::App* addSweepCommand(CLI::App& cli, SweepOptions& options);
// Returns 0 when every variant finished, else the first failed variant's exit code.
int sweepCommand(const SweepOptions& options);

}  // namespace fracture::app
