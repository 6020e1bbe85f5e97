#pragma once
// What a run may delete in its output folder: only what runs wrote there. A new run
// removes the last run's frames (app/run/frame_outputs.cpp, removeFramesAfter); before
// it does, this refuses a folder whose frame files no run wrote (it has no run.jsonl,
// the log every run writes first) and an entry named like a frame file that is not a
// file (a folder `frame_00001.png`), which the run could neither delete nor replace.
#include <filesystem>
#include <string>

namespace fracture::app {

inline constexpr const char* kRunLogFile = "run.jsonl";

// Throws Error(Input) naming the folder, the entry and what to do; `resumed`: the
// folder holds the checkpoint this run goes on from, so a run wrote it.
void checkOutputFolder(const std::string& dir, bool resumed);

// Removes a file the last run wrote there; none there is fine. Throws Error(Output)
// naming the path and the reason when it cannot (a folder of that name, say), never a
// bare filesystem_error (exit 70).
void removeRunFile(const std::filesystem::path& path);

}  // namespace fracture::app
