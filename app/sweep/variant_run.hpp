#pragma once
// One variant of a sweep as a `fracture run` child: the argument list (a fresh run, or
// --resume from the checkpoint in its folder), whether it is done, and the status file
// the sweep keeps for it (DIR/status/<name>.json: exit code, message, seconds, attempts,
// and a hash of the scene it ran, so a variant whose scene has changed is not done).
#include <string>
#include <vector>

#include "app/sweep/sweep_spec.hpp"

namespace fracture::app {

// How every variant of a sweep is run.
struct VariantRunOptions {
  std::string program;      // the fracture executable
  int frames = -1;          // --frames for every variant (-1: each scene's duration)
  bool render = true;       // false: --no-render
  int checkpointEvery = 1;  // --checkpoint-every: how much a killed variant loses
  int threads = 0;          // --threads for each child (0: its default, all cores)
};

struct VariantStatus {
  bool present = false;
  int exitCode = -1;
  std::string message;  // the last "fracture: ..." line of the last attempt, if any
  double seconds = 0;   // wall time over all attempts
  int attempts = 0;
  std::string scene;    // sceneHash of the variant's scene text the last attempt ran
};

// FNV-1a of the variant's scene text, in hex.
std::string sceneHash(const SweepVariant& v);

std::string statusPath(const SweepSpec& sweep, const SweepVariant& v);  // DIR/status/<name>.json
std::string logPath(const SweepSpec& sweep, const SweepVariant& v);     // DIR/logs/<name>.log
VariantStatus readVariantStatus(const std::string& path);
void writeVariantStatus(const std::string& path, const VariantStatus& status);

// The variant's last frame: --frames, else its scene's duration times frame rate.
int plannedFrames(const SweepVariant& v, const VariantRunOptions& o);
// Its last attempt ran its present scene and exited 0, and its run log reaches the
// planned last frame and ends in no stop line.
bool variantDone(const SweepSpec& sweep, const SweepVariant& v, const VariantRunOptions& o);
// Its folder holds a checkpoint to go on from.
bool hasCheckpoint(const SweepSpec& sweep, const SweepVariant& v);
// `fracture run VARIANT.yaml [--resume DIR] --checkpoint-every N -q ...`.
std::vector<std::string> runArguments(const SweepSpec& sweep, const SweepVariant& v, const VariantRunOptions& o,
                                      bool resume);
// The last line of `log` after byte `from` that starts "fracture: " (the run's error).
std::string lastErrorLine(const std::string& log, long long from);

}  // namespace fracture::app
