#pragma once
// Reads the frame lines of a run log (run.jsonl, app/run/run_log.hpp) back: what
// `fracture render` needs of each frame, its time and the obstacles' poses, exact to
// the bit (the log writes every double as 17 significant digits).
#include <string>
#include <vector>

#include "app/run/run_log.hpp"

namespace fracture::app {

struct LoggedFrame {
  int frame = 0;
  double time = 0;  // s
  std::vector<RunLog::Extra::ObstaclePose> obstacles;
};

// The frame lines in file order (the header and a stop line are skipped). A run still
// going has written whole lines only (the log is rewritten atomically). Throws
// Error(Input) naming the file and line of a line it cannot read.
std::vector<LoggedFrame> readLoggedFrames(const std::string& path);

}  // namespace fracture::app
