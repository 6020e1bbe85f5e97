#pragma once
// The `fracture` subcommands, callable from tests as well as from main().
#include <ostream>
#include <string>

namespace fracture::app {

struct RunOptions {
  std::string scene;
  std::string output;      // overrides the scene's output folder
  int frames = -1;         // overrides duration: simulate this many frames
  bool render = true;
  bool quiet = false;
  bool checkMesh = false;  // check the mesh invariants every frame
  bool ply = true;         // write the per-frame surface PLY files
};

// Returns the process exit code; throws Error for bad input and unstable runs.
int runCommand(const RunOptions& options);
// Validates the scene, meshes it and prints what a run would do.
int checkCommand(const std::string& scene, std::ostream& out);

}  // namespace fracture::app
