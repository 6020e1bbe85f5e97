#pragma once
// The `fracture` subcommands, callable from tests as well as from main(). `run` and
// `study` are declared in their rooms (app/run/run_command.hpp,
// app/study/study_command.hpp); the commands that only wire rooms together, here.
#include <ostream>
#include <string>
#include <vector>

#include "app/run/run_command.hpp"
#include "app/study/study_command.hpp"

namespace fracture::app {

struct TurntableOptions {
  std::string scene;
  std::string output;
  double time = 0;         // simulate to this time first, s
  int views = 12;
  int width = 0, height = 0, spp = 0;
  std::string backend;
  bool quiet = false;
};

struct ContactSheetCommandOptions {
  std::string folder;      // a run's output folder (frame_NNNNN.png and run.jsonl)
  std::string output;      // default <folder>/contact_sheet.png
  int count = 12;          // frames to pick, evenly spaced
  int columns = 0;
  int downscale = 1;       // shrink each frame by this integer factor first
  std::vector<int> frames; // explicit frame numbers instead of count
};

// Validates the scene, meshes it and prints what a run would do.
int checkCommand(const std::string& scene, std::ostream& out);
int turntableCommand(const TurntableOptions& options);
int contactSheetCommand(const ContactSheetCommandOptions& options);

}  // namespace fracture::app
