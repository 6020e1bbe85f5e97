#pragma once
// The `fracture` subcommands, callable from tests as well as from main().
#include <ostream>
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
  // Render overrides (0 / empty: the scene's).
  int width = 0, height = 0;
  int spp = 0;
  std::string backend;
  bool video = false;      // encode frames to an MP4 with ffmpeg when it is installed
  bool profile = false;    // print the per-stage time table at the end
  int checkpointEvery = 0; // write DIR/checkpoint.bin every this many frames (0: only on interrupt)
  std::string resume;      // a run's output folder: go on from its checkpoint
  std::string program = "fracture";  // argv[0], for the resume command an interrupt prints
};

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

struct StudyOptions {
  std::string scene;                     // a scene, usually a benchmark (with `measure:`)
  std::vector<std::string> integrators;  // default: the scene's
  std::vector<double> stepFactors = {0.9, 0.45, 0.225, 0.1125};  // fractions of the stable bound
  std::vector<double> meshSizes;         // m; default: the scene's
  std::string output;                    // default out/study/<name>
  long long stabilitySteps = 0;          // > 0: also bisect each integrator's largest stable step
  double referenceFactor = 0;            // > 0: errors against symplectic Euler at this factor (app/study.hpp)
  bool structured = false;               // regular meshes for box bodies (app/structured_box.hpp)
  bool quiet = false;
};

// Returns the process exit code; throws Error for bad input and unstable runs.
int runCommand(const RunOptions& options);
// Validates the scene, meshes it and prints what a run would do.
int checkCommand(const std::string& scene, std::ostream& out);
int turntableCommand(const TurntableOptions& options);
int contactSheetCommand(const ContactSheetCommandOptions& options);
int studyCommand(const StudyOptions& options);  // app/study_command.cpp

}  // namespace fracture::app
