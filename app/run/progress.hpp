#pragma once
// Progress of a run on stderr: a one-line bar redrawn in place on a terminal,
// plain periodic lines (every 10 s or 10%) when stderr is a file or pipe. There, a
// heartbeat thread also prints a line every `beatSeconds` inside a frame that takes
// longer, so a long frame is not silence (it reads only what update() handed it).
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace fracture::app {

class Progress {
public:
  Progress(int totalFrames, double duration, bool quiet, double beatSeconds = 10);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void update(int frame, double time, long long steps);
  void finish();  // idempotent: ends the bar's line and stops the heartbeat

private:
  void beat();  // the heartbeat thread
  int totalFrames_;
  double duration_;
  bool quiet_, terminal_;
  double beatSeconds_;
  std::chrono::steady_clock::time_point start_, lastPrint_, lastFrame_;
  int lastDecile_ = 0;
  int frame_ = -1;  // the last frame update() was given; -1 before the first
  bool stopping_ = false, finished_ = false;
  std::mutex mutex_;  // guards the fields above against the heartbeat, and stderr's lines
  std::condition_variable wake_;
  std::thread heartbeat_;
};

std::string formatSeconds(double s);

}  // namespace fracture::app
