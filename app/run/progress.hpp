#pragma once
// Progress of a run on stderr: a one-line bar redrawn in place on a terminal,
// plain periodic lines (every 10 s or 10%) when stderr is a file or pipe.
#include <chrono>
#include <string>

namespace fracture::app {

class Progress {
public:
  Progress(int totalFrames, double duration, bool quiet);
  void update(int frame, double time, long long steps);
  void finish();

private:
  int totalFrames_;
  double duration_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_, lastPrint_;
  int lastDecile_ = 0;
};

std::string formatSeconds(double s);

}  // namespace fracture::app
