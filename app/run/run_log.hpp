#pragma once
// The run log: one JSON object per line (run.jsonl), one line per frame plus a first
// line describing the run and, on a stop, a last line saying why. Rewritten
// atomically after every frame so it is always complete.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "sim/fragments.hpp"
#include "sim/world.hpp"

namespace fracture::app {

class RunLog {
public:
  explicit RunLog(std::string path) : path_(std::move(path)) {}
  void header(const std::string& scene, const sim::World& world);
  struct Extra {
    std::vector<std::vector<sim::Fragment>> fragments;  // per body
    long long nodesSplit = 0;      // fracture splits since the previous frame
    long long pinchesSeparated = 0;  // pinched nodes separated since the previous frame
    bool fractureChecked = false;  // a fracture stage ran (some body can break)
    std::string state;             // hex state hash (app/run/checkpoint.hpp), empty: none
    // The rigid obstacles' poses at the frame (an "obstacles" list; left out when none).
    struct ObstaclePose {
      std::string name;
      sim::Vec3 position;                 // centre, m
      Eigen::Quaterniond orientation;     // world from shape
    };
    std::vector<ObstaclePose> obstacles;
  };
  void frame(int frame, const sim::World& world, const Extra& extra);
  void stop(const std::string& reason, int exitCode);
  void flush();
  const std::string& text() const { return text_; }
  // A resumed run goes on from the log its checkpoint kept (header and frames so far).
  void resumeFrom(std::string text) { text_ = std::move(text); }

private:
  std::string path_, text_;
  long long viscousIterations_ = 0;  // World::viscousIterations at the last frame
};

// JSON number: shortest exact form; non-finite values become null.
std::string jsonNumber(double v);
std::string jsonString(const std::string& s);

}  // namespace fracture::app
