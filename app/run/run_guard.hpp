#pragma once
// What keeps a long run safe from its surroundings: SIGINT/SIGTERM turned into a stop
// at the next step boundary, and a lock on the output folder so two runs never
// interleave their frames.
#include <atomic>
#include <string>

namespace fracture::app {

// Installs SIGINT and SIGTERM handlers that set the flag (a second signal kills as
// usual); restores the previous handlers when destroyed.
class InterruptGuard {
public:
  InterruptGuard();
  ~InterruptGuard();
  const std::atomic<bool>* flag() const;
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// Holds an exclusive flock on DIR/.lock for its lifetime; throws Error(Output) naming
// the folder and the holder's pid when another run has it.
class OutputLock {
public:
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

private:
  int fd_ = -1;
  std::string path_;
};

}  // namespace fracture::app
