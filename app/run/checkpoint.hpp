#pragma once
// Checkpoints of a run (`fracture run --checkpoint-every N`, `--resume DIR`): the whole
// simulation state (sim::World::saveState) plus what the frame loop needs to go on as if
// it had never stopped: the last frame on disk, the render options the frames were made
// with, the run log so far and the stage times.
//
// File layout (DIR/checkpoint.bin, written atomically; the one before is kept as
// checkpoint.prev.bin):
//   "FRACCKPT"  u32 format version  u64 payload bytes  u64 FNV-1a of the payload
//   payload: build identity, scene file hash, initial state hash, run fields, run log,
//            stage times, world state
// A checkpoint is refused (Error(Input), exit 2) when it is not one, is truncated or
// corrupt, was written by another build (results could differ in the last bit) or for
// another scene, each with its own message.
#include <cstdint>
#include <map>
#include <string>

#include "sim/world.hpp"

namespace fracture::app {

inline constexpr const char* kCheckpointFile = "checkpoint.bin";
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.bin";
inline constexpr std::uint32_t kCheckpointFormat = 1;

// What must match for a checkpoint to be resumed.
struct CheckpointIdentity {
  std::string build;               // buildIdentity()
  std::uint64_t sceneFile = 0;     // FNV-1a of the scene file's bytes
  std::uint64_t initialState = 0;  // stateHash of the world as built from the scene
};

// The frame loop's side of a checkpoint.
struct CheckpointRun {
  int lastFrame = -1;        // frames 0..lastFrame are on disk; the run goes on with lastFrame + 1
  int checkpointEvery = 0;   // frames between checkpoints (0: only on interrupt)
  // The render options the frames were made with (resolved: the scene's or overridden).
  int width = 0, height = 0, spp = 0, backend = 0;
  bool render = true, ply = true, vtu = false, obj = false;
  std::string runLog;        // run.jsonl up to lastFrame, without a stop line
  std::map<std::string, double> stageSeconds;
};

struct LoadedCheckpoint {
  std::string path;
  CheckpointRun run;
  std::string world;  // World::saveState bytes
};

// FRACTURE_VERSION plus a hash of this executable's bytes: a checkpoint resumes only in
// the build that wrote it, since another build may round differently.
const std::string& buildIdentity();
// FNV-1a of World::saveState: equal hashes, equal state (the run log's "state" field).
std::uint64_t stateHash(const sim::World& world);
std::string hex(std::uint64_t v);
// Throws Error(Input) when the scene file cannot be read.
CheckpointIdentity identityFor(const std::string& scenePath, const sim::World& builtWorld);

// Writes DIR/checkpoint.bin atomically (temporary name, fsync, rename); a previous one
// becomes checkpoint.prev.bin first, by a hard link, so at every instant one complete
// checkpoint is on disk under checkpoint.bin. Throws Error(Output).
void writeCheckpoint(const std::string& dir, const CheckpointIdentity& id, const CheckpointRun& run,
                     const sim::World& world);
// The bytes writeCheckpoint writes (for tests).
std::string checkpointBytes(const CheckpointIdentity& id, const CheckpointRun& run, const sim::World& world);
// Reads `path` (a checkpoint file, or a folder holding checkpoint.bin) and checks
// format, integrity, build and scene against `expected`. Throws Error(Input).
LoadedCheckpoint readCheckpoint(const std::string& path, const CheckpointIdentity& expected);
// Puts the checkpoint's state into a world freshly built from the same scene.
void restoreWorld(const LoadedCheckpoint& checkpoint, sim::World& world);

}  // namespace fracture::app
