#pragma once
// `fracture run`: simulate a scene and write its frames (app/run/run_command.cpp).
#include <string>
#include <vector>

namespace fracture::app {

struct RunOptions {
  std::string scene;
  std::string output;      // overrides the scene's output folder
  int frames = -1;         // overrides duration: simulate this many frames
  bool render = true;
  bool quiet = false;
  bool checkMesh = false;  // check the mesh invariants every frame
  bool ply = true;         // write the per-frame surface PLY files
  // Output formats per frame (app/scene/output_spec.hpp); empty: the scene's.
  std::vector<std::string> outputs;
  // Render overrides (0 / empty: the scene's).
  int width = 0, height = 0;
  int spp = 0;
  std::string backend;
  bool video = false;      // encode frames to an MP4 with ffmpeg when it is installed
  double videoFps = 30;    // frames per second of video (the simulation's own rate gives real time)
  bool profile = false;    // print the per-stage time table at the end
  int checkpointEvery = 0; // write DIR/checkpoint.bin every this many frames (0: only on interrupt)
  std::string resume;      // a run's output folder: go on from its checkpoint
  std::string program = "fracture";  // argv[0], for the resume command an interrupt prints
};

// Returns the process exit code; throws Error for bad input and unstable runs.
int runCommand(const RunOptions& options);

}  // namespace fracture::app
