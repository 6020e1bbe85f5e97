#pragma once
// Wall-clock seconds spent per stage of a run (forces, contact, integrate, ...).
#include <chrono>
#include <map>
#include <string>
#include <utility>

namespace fracture::sim {

class StageTimes {
public:
  void add(const std::string& stage, double seconds) { seconds_[stage] += seconds; }
  // For a part of a stage measured by the stage itself ("fracture/remesh"): its total so far.
  void set(const std::string& stage, double seconds) { seconds_[stage] = seconds; }
  const std::map<std::string, double>& seconds() const { return seconds_; }
  void clear() { seconds_.clear(); }

private:
  std::map<std::string, double> seconds_;
};

// Adds the time from construction to destruction to one stage.
class ScopedStage {
public:
  ScopedStage(StageTimes& times, std::string stage)
      : times_(times), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~ScopedStage() {
    times_.add(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
  }

private:
  StageTimes& times_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace fracture::sim
