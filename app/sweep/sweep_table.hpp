#pragma once
// The gathered results of a sweep, one row per variant: the varied values, fragments,
// pieces of at least 1% of the volume (of the mass, for bodies of one density),
// total energy, steps and time simulated at the last frame, the wall seconds of its
// `fracture run` attempts, and its exit code and message. Written as DIR/sweep.csv and
// DIR/sweep.md (atomically).
#include <ostream>
#include <string>
#include <vector>

#include "app/sweep/variant_run.hpp"

namespace fracture::app {

struct SweepRow {
  std::string name;
  std::vector<std::string> values;  // as the sweep's keys
  bool ran = false;                 // a run log with frames exists
  int lastFrame = -1, plannedFrame = 0;
  int fragments = 0, pieces = 0;
  double energy = 0, time = 0, seconds = 0;
  long long steps = 0;
  std::string state;                // the last frame's state hash
  int exitCode = -1;                // -1: never run (or no status recorded)
  std::string message;
};

std::vector<SweepRow> gatherRows(const SweepSpec& sweep, const VariantRunOptions& options);
std::string sweepCsv(const SweepSpec& sweep, const std::vector<SweepRow>& rows);
std::string sweepMarkdown(const SweepSpec& sweep, const std::vector<SweepRow>& rows);
// Writes sweep.csv and sweep.md into the sweep's folder and prints the markdown table.
void writeSweepTable(const SweepSpec& sweep, const std::vector<SweepRow>& rows, std::ostream& out);

}  // namespace fracture::app
