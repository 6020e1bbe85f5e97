#include "app/run/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

namespace fracture::app {

std::string formatSeconds(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%dm%02ds", int(s / 60), int(s) % 60);
  else
    std::snprintf(b, sizeof b, "%dh%02dm", int(s / 3600), int(s / 60) % 60);
  return b;
}

Progress::Progress(int totalFrames, double duration, bool quiet, double beatSeconds)
    : totalFrames_(totalFrames), duration_(duration), quiet_(quiet), terminal_(::isatty(STDERR_FILENO) == 1),
      beatSeconds_(beatSeconds), start_(std::chrono::steady_clock::now()), lastPrint_(start_), lastFrame_(start_) {
  if (!quiet_ && !terminal_ && beatSeconds_ > 0) heartbeat_ = std::thread([this] { beat(); });
}

Progress::~Progress() { finish(); }

void Progress::beat() {
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(beatSeconds_));
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_until(lock, lastPrint_ + period);
    const auto now = std::chrono::steady_clock::now();
    if (stopping_ || now - lastPrint_ < period) continue;
    const double inFrame = std::chrono::duration<double>(now - lastFrame_).count();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (frame_ < 0)
      std::fprintf(stderr, "working on the first frame  elapsed %s\n", formatSeconds(elapsed).c_str());
    else
      std::fprintf(stderr, "frame %d/%d in progress  %s since frame %d  elapsed %s\n", frame_ + 1, totalFrames_,
                   formatSeconds(inFrame).c_str(), frame_, formatSeconds(elapsed).c_str());
    std::fflush(stderr);
    lastPrint_ = now;
  }
}

void Progress::update(int frame, double time, long long steps) {
  if (quiet_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  frame_ = frame;
  lastFrame_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = totalFrames_ > 0 ? double(frame) / totalFrames_ : 1.0;
  const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  const double rate = elapsed > 0 ? steps / elapsed : 0;
  if (terminal_) {
    // The line fits the terminal's width as it is now (a resized window too), and is
    // cleared before it is drawn, so it never wraps or leaves a longer line's tail.
    winsize size{};
    const int columns = ::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0 ? size.ws_col : 80;
    char status[160];
    std::snprintf(status, sizeof status, " frame %d/%d  t = %.4f/%.4g s  %.0f steps/s  ETA %s", frame, totalFrames_,
                  time, duration_, rate, formatSeconds(eta).c_str());
    const int room = columns - 1 - int(std::strlen(status));  // the last column stays empty: no wrap
    const int width = std::clamp(room - 2, 0, 30), filled = int(fraction * width);
    std::string line = width >= 5 ? "[" + std::string(filled, '#') + std::string(width - filled, ' ') + "]" : "";
    line = (line + status).substr(0, std::size_t(std::max(columns - 1, 0)));
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    std::fflush(stderr);
    return;
  }
  const int decile = int(fraction * 10);
  if (decile > lastDecile_ || std::chrono::duration<double>(now - lastPrint_).count() >= 10 || frame == totalFrames_) {
    std::fprintf(stderr, "frame %d/%d  t = %.4f s  %lld steps  %.0f steps/s  elapsed %s  ETA %s\n", frame,
                 totalFrames_, time, steps, rate, formatSeconds(elapsed).c_str(), formatSeconds(eta).c_str());
    lastDecile_ = decile;
    lastPrint_ = now;
  }
}

void Progress::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (finished_) return;
    finished_ = stopping_ = true;
  }
  wake_.notify_all();
  if (heartbeat_.joinable()) heartbeat_.join();
  if (!quiet_ && terminal_) std::fprintf(stderr, "\n");
}

}  // namespace fracture::app
