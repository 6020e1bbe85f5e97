#include "app/cli/command_line.hpp"

#include <algorithm>
#include <iostream>

#include "app/run/plot_command.hpp"
#include "app/run/render_overrides.hpp"
#include "sim/error.hpp"

namespace {

// "--resolution 1280x720" into width and height.
void addResolution(CLI::App* cmd, int& width, int& height) {
  cmd->add_option_function<std::string>(
         "--resolution",
         [&](const std::string& s) {
           if (!fracture::app::parseResolution(s, width, height))
             throw CLI::ValidationError("--resolution", "must be WIDTHxHEIGHT, 16 to 8192 each, got " + s);
         },
         "image size, e.g. 1280x720 (default: the scene's)");
}

// The index of the command word in argv (the first word that is neither an option
// nor --threads' value), or argc when there is none.
int commandIndex(const std::vector<std::string>& argv) {
  const int argc = int(argv.size());
  for (int i = 1; i < argc; ++i) {
    const std::string& word = argv[i];
    if (word == "--threads")
      ++i;  // its value
    else if (!word.empty() && word[0] != '-')
      return i;
  }
  return argc;
}

// idiff's single-dash long options (-fail 0.01) as this command line spells them
// (--fail 0.01), so a script written for idiff runs `fracture diff` unchanged.
std::vector<std::string> idiffSpellings(std::vector<std::string> args) {
  static const char* const kLong[] = {"-fail",     "-failpercent", "-hardfail", "-allowfailures",
                                      "-warn",     "-warnpercent", "-hardwarn", "-scale"};
  const int command = commandIndex(args);
  if (command == int(args.size()) || args[command] != "diff") return args;
  for (std::size_t i = command + 1; i < args.size(); ++i)
    for (const char* name : kLong)
      if (args[i] == name) args[i] = std::string("-") + name;
  return args;
}

// A threshold: a number >= 0 (inf allowed); NaN and negatives are refused.
const CLI::Validator kThreshold(
    [](std::string& text) {
      double v = 0;
      try {
        v = std::stod(text);
      } catch (const std::exception&) {
        return "must be a number, got '" + text + "'";
      }
      return v >= 0 ? std::string() : "must be a number >= 0, got '" + text + "'";
    },
    "NUMBER >= 0");
// A count >= 0 for int options: CLI::NonNegativeNumber's message prints its upper end,
// the largest double, as a 309-digit number (issue 22 item 14).
const CLI::Validator kCount = CLI::Range(0, 2000000000);
// A percentage in [0, 100]; NaN is refused (CLI::Range lets it through).
const CLI::Validator kPercent(
    [](std::string& text) {
      double v = -1;
      try {
        v = std::stod(text);
      } catch (const std::exception&) {
      }
      return v >= 0 && v <= 100 ? std::string() : "must be a percentage from 0 to 100, got '" + text + "'";
    },
    "PERCENT");

// The edit distance between two words (insertions, deletions, substitutions).
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// A first word that names no command gets a message saying so (with the nearest
// command), not CLI11's "A subcommand is required". Empty when the word is a command
// or there is none (CLI11 then reports as usual).
std::string unknownCommandMessage(CLI::App& cli, const std::vector<std::string>& argv) {
  if (const int i = commandIndex(argv); i < int(argv.size())) {
    const std::string& word = argv[i];
    std::string names, nearest;
    std::size_t best = std::string::npos;
    for (const CLI::App* sub : cli.get_subcommands([](CLI::App*) { return true; })) {
      if (sub->check_name(word)) return "";
      names += (names.empty() ? "" : ", ") + sub->get_name();
      if (const std::size_t d = editDistance(word, sub->get_name()); d < best) best = d, nearest = sub->get_name();
    }
    std::string message = "unknown command '" + word + "'";
    if (best <= 2) message += " (did you mean '" + nearest + "'?)";
    return message + "; the commands are " + names + " (fracture --help)";
  }
  return "";
}

CLI::App* addRunCommand(CLI::App& cli, fracture::app::RunOptions& run, const std::string& program) {
  CLI::App* runCmd = cli.add_subcommand("run", "simulate a scene and write its frames");
  runCmd->add_option("scene", run.scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  runCmd->add_option("--output,-o", run.output, "output folder (default: the scene's, out/<name>)");
  runCmd->add_option("--frames", run.frames, "simulate this many frames instead of the scene's duration")
      ->check(kCount);
  runCmd->add_flag(
      "--no-render", [r = &run](std::size_t) { r->render = false; }, "skip rendering (no renderer starts)");
  runCmd->add_option_function<std::string>(
      "--outputs",
      [r = &run](const std::string& list) {
        r->outputs.clear();
        for (std::size_t at = 0; at <= list.size();) {
          const std::size_t comma = std::min(list.find(',', at), list.size());
          r->outputs.push_back(list.substr(at, comma - at));
          at = comma + 1;
        }
      },
      "files per frame, comma-separated: png, ply, vtu, obj (default: the scene's `outputs`, else png,ply)");
  runCmd->add_flag("--quiet,-q", run.quiet, "no progress output");
  runCmd->add_flag("--check-mesh", run.checkMesh, "check the mesh invariants after every frame");
  runCmd->add_flag("--profile", run.profile, "print seconds per stage (forces, contact, fracture, render, ...) at the end");
  runCmd->add_flag("--video", run.video, "also encode out/<scene>/video.mp4 with ffmpeg, if installed");
  runCmd->add_option("--video-fps", run.videoFps,
                     "frames per second of video (default 30; the scene's frame_rate plays in real time)")
      ->check(CLI::Range(0.01, 1000.0));
  runCmd->add_option("--checkpoint-every", run.checkpointEvery,
                     "write the whole state to <output>/checkpoint.bin every N frames (and on SIGINT/SIGTERM)")
      ->check(CLI::PositiveNumber);
  runCmd->add_option("--resume", run.resume,
                     "go on from the checkpoint in this output folder; the frames come out as if never stopped");
  run.program = program;
  addResolution(runCmd, run.width, run.height);
  runCmd->add_option("--spp", run.spp, "samples per pixel (default: the scene's)")->check(CLI::Range(1, 1024));
  runCmd->add_option("--backend", run.backend, "embree (ray tracer, default) or osmesa (rasterizer)")
      ->check(CLI::IsMember({"embree", "osmesa"}));
  return runCmd;
}

CLI::App* addTurntableCommand(CLI::App& cli, fracture::app::TurntableOptions& turn) {
  CLI::App* turnCmd = cli.add_subcommand("turntable", "simulate to a time, then render views orbiting the bodies");
  turnCmd->add_option("scene", turn.scene, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  turnCmd->add_option("--time", turn.time, "simulated time to show, s (default 0)")->check(kThreshold);
  turnCmd->add_option("--views", turn.views, "number of views (default 12)")->check(CLI::Range(1, 360));
  turnCmd->add_option("--output,-o", turn.output, "output folder (default: the scene's)");
  addResolution(turnCmd, turn.width, turn.height);
  turnCmd->add_option("--spp", turn.spp, "samples per pixel")->check(CLI::Range(1, 1024));
  turnCmd->add_option("--backend", turn.backend, "embree or osmesa")->check(CLI::IsMember({"embree", "osmesa"}));
  turnCmd->add_flag("--quiet,-q", turn.quiet, "no progress output");
  return turnCmd;
}

CLI::App* addContactSheetCommand(CLI::App& cli, fracture::app::ContactSheetCommandOptions& sheet) {
  CLI::App* sheetCmd = cli.add_subcommand("contact-sheet", "a grid of a run's frames in one PNG, labelled with time");
  sheetCmd->add_option("folder", sheet.folder, "a run's output folder")->required();
  sheetCmd->add_option("--output,-o", sheet.output, "PNG to write (default <folder>/contact_sheet.png)");
  sheetCmd->add_option("--count,-n", sheet.count, "frames to pick, evenly spaced (default 12)")->check(CLI::Range(1, 400));
  sheetCmd->add_option("--frames", sheet.frames, "explicit frame numbers instead of --count");
  sheetCmd->add_option("--columns", sheet.columns, "columns (default: about square)")->check(CLI::Range(1, 100));
  sheetCmd->add_option("--downscale", sheet.downscale, "shrink each frame by this factor (default 1)")
      ->check(CLI::Range(1, 16));
  return sheetCmd;
}

CLI::App* addDiffCommand(CLI::App& cli, std::string& diffA, std::string& diffB, fracture::render::DiffOptions& diff) {
  CLI::App* diffCmd = cli.add_subcommand("diff", "compare two PNGs or two folders of frames (idiff semantics)");
  diffCmd->add_option("a", diffA, "reference image or folder")->required();
  diffCmd->add_option("b", diffB, "image or folder to compare")->required();
  // Thresholds as idiff spells them (-fail, -failpercent, ...: see idiffSpellings) or
  // with two dashes; a negative, NaN or over-100 value is refused (exit 2).
  diffCmd->add_option("--fail", diff.thresholds.fail, "per-channel error for a pixel to fail, in [0,1] (default 1e-6)")
      ->check(kThreshold);
  diffCmd->add_option("--failpercent", diff.thresholds.failPercent, "percent of failing pixels allowed (default 0)")
      ->check(kPercent);
  diffCmd->add_option("--hardfail", diff.thresholds.hardFail, "any channel error above this fails the image")
      ->check(kThreshold);
  diffCmd->add_option("--warn", diff.thresholds.warn, "per-channel error for a pixel to warn (default 1e-6)")
      ->check(kThreshold);
  diffCmd->add_option("--warnpercent", diff.thresholds.warnPercent, "percent of warning pixels allowed (default 0)")
      ->check(kPercent);
  diffCmd->add_option("--hardwarn", diff.thresholds.hardWarn, "any channel error above this warns")
      ->check(kThreshold);
  diffCmd->add_option("--allowfailures", diff.thresholds.allowFailures, "this many pixels may fail by any amount");
  diffCmd->add_option("-o,--diff-folder", diff.diffOutput,
                      "write amplified difference pictures: the picture's path for two files, a folder for two "
                      "folders (default: none)");
  diffCmd->add_option("--scale", diff.diffScale, "amplification of the difference pictures (default 0: normalize)")
      ->check(kThreshold);
  return diffCmd;
}

CLI::App* addRenderCommand(CLI::App& cli, fracture::app::RenderOptions& r) {
  CLI::App* cmd = cli.add_subcommand("render", "draw a run's frames again from what it saved, without simulating");
  cmd->add_option("folder", r.folder, "a run's output folder (finished or still running)")->required();
  cmd->add_option("--frames", r.frames, "A:B (frames A to B, both included), A: (A to the last so far) or N "
                                        "(default: every frame so far)");
  cmd->add_option("--camera", r.camera,
                  "auto (frame frame 0 again), whole_run (frame every frame at once) or "
                  "PX,PY,PZ,LX,LY,LZ[,FOV_DEG] (default: the run's)");
  addResolution(cmd, r.width, r.height);
  cmd->add_option("--spp", r.spp, "samples per pixel (default: the run's)")->check(CLI::Range(1, 1024));
  cmd->add_option("--backend", r.backend, "embree or osmesa (default: the run's)")
      ->check(CLI::IsMember({"embree", "osmesa"}));
  cmd->add_option("--scene", r.scene, "draw with this scene file's render section instead of the run's")
      ->check(CLI::ExistingFile);
  cmd->add_option("--output,-o", r.output, "folder for the PNGs (default: the run's folder when nothing is "
                                           "overridden, else <folder>/render)");
  cmd->add_flag("--replace-frames", r.replaceFrames, "let overridden frames replace the run's own PNGs (-o <folder>)");
  cmd->add_flag("--quiet,-q", r.quiet, "no progress output");
  return cmd;
}

CLI::App* addStudyCommand(CLI::App& cli, fracture::app::StudyOptions& study) {
  CLI::App* studyCmd = cli.add_subcommand("study", "error against run time over integrators, steps and meshes");
  studyCmd->add_option("scene", study.scene, "scene or benchmark (scenes/benchmarks/*.yaml)")->required()->check(CLI::ExistingFile);
  studyCmd->add_option("--integrators", study.integrators, "symplectic_euler forward_euler taylor2 imex (default: the scene's)");
  studyCmd->add_option("--step-factors", study.stepFactors, "fractions of the stable step bound")->check(CLI::PositiveNumber);
  studyCmd->add_option("--mesh-sizes", study.meshSizes, "element sizes, m (default: the scene's)")->check(CLI::PositiveNumber);
  studyCmd->add_option("--output,-o", study.output, "output folder (default out/study/<name>)");
  studyCmd->add_option("--reference-factor", study.referenceFactor,
                       "errors against symplectic Euler at this fraction of its stable bound (not the exact answer)")
      ->check(CLI::PositiveNumber);
  studyCmd->add_option("--stable-steps", study.stabilitySteps, "also bisect the largest stable step, N steps per trial");
  studyCmd->add_flag("--structured", study.structured, "regular six-tet-cube meshes for box bodies (clean mesh orders)");
  studyCmd->add_flag("--quiet,-q", study.quiet, "no progress output");
  return studyCmd;
}

}  // namespace

namespace fracture::app {

CommandLine::CommandLine(const std::string& program) {
  cli_.set_version_flag("--version", FRACTURE_VERSION);
  cli_.require_subcommand(1);
  cli_.fallthrough();  // inherited by the subcommands: --threads may also follow the command
  cli_.add_option("--threads", threads_, "worker threads (default: all cores); results are identical for any count")
      ->check(kCount);
  runCmd_ = addRunCommand(cli_, run_, program);
  checkCmd_ = cli_.add_subcommand("check", "validate a scene and print what a run would do");
  checkCmd_->add_option("scene", checkScene_, "scene file (YAML)")->required()->check(CLI::ExistingFile);
  turnCmd_ = addTurntableCommand(cli_, turn_);
  sheetCmd_ = addContactSheetCommand(cli_, sheet_);
  diffCmd_ = addDiffCommand(cli_, diffA_, diffB_, diff_);
  renderCmd_ = addRenderCommand(cli_, render_);
  studyCmd_ = addStudyCommand(cli_, study_);
  plotCmd_ = cli_.add_subcommand("plot", "DIR/run.png: energies, fragment count and time step against time (gnuplot)");
  plotCmd_->add_option("folder", plotFolder_, "a run's output folder (holding run.jsonl)")->required();
  sweepCmd_ = addSweepCommand(cli_, sweep_);
}

std::optional<int> CommandLine::parse(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err) {
  if (const std::string unknown = unknownCommandMessage(cli_, argv); !unknown.empty()) {
    err << "fracture: " << unknown << "\n";
    return 2;
  }
  std::vector<std::string> args = idiffSpellings(argv);
  std::vector<char*> argPointers;
  for (std::string& a : args) argPointers.push_back(a.data());
  try {
    cli_.parse(int(argPointers.size()), argPointers.data());
  } catch (const CLI::ParseError& e) {
    const int code = cli_.exit(e, out, err);
    return code == 0 ? 0 : 2;
  }
  return std::nullopt;
}

int CommandLine::execute(std::ostream& err) {
  try {
    if (*runCmd_) return runCommand(run_);
    if (*checkCmd_) return checkCommand(checkScene_, std::cout);
    if (*turnCmd_) return turntableCommand(turn_);
    if (*renderCmd_) return renderCommand(render_);
    if (*sheetCmd_) return contactSheetCommand(sheet_);
    if (*studyCmd_) return studyCommand(study_);
    if (*plotCmd_) return plotCommand(plotFolder_);
    if (*sweepCmd_) return sweepCommand(sweep_);
    if (*diffCmd_) return render::printDiffReport(render::diffPaths(diffA_, diffB_, diff_), std::cout);
  } catch (const Error& e) {
    err << "fracture: " << e.what() << "\n";
    return e.exitCode();
  } catch (const std::exception& e) {
    err << "fracture: internal error: " << e.what() << "\n";
    return 70;
  }
  return 0;
}

}  // namespace fracture::app
