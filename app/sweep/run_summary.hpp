#pragma once
// What a sweep reads back from a variant's run log (DIR/run.jsonl, app/run/run_log.hpp):
// how far it got, how it ended and the outcome at its last frame.
#include <string>

namespace fracture::app {

struct RunSummary {
  bool present = false;    // the log exists and has a header line
  int lastFrame = -1;      // the last frame line's frame
  double time = 0;         // s, at the last frame
  long long steps = 0;
  int fragments = 0;
  int piecesOverOnePercent = 0;  // fragments of at least 1% of the volume at the last frame
  double totalEnergy = 0;  // J, at the last frame
  std::string state;       // the last frame's state hash
  bool stopped = false;    // a stop line ends the log (an error or an interrupt)
  std::string stopReason;
  int stopExitCode = 0;
};

// Reads `dir`/run.jsonl; an absent or unreadable log gives present = false.
RunSummary readRunSummary(const std::string& dir);

}  // namespace fracture::app
