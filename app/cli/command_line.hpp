#pragma once
// The command line of `fracture`: every subcommand and its options (CLI11), parsed into
// the commands' option structs, then run. main() is only this; tests and the CLI fuzz
// target (tests/fuzz/fuzz_cli.cpp) parse without running.
#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/run/render_command.hpp"
#include "app/sweep/sweep_command.hpp"
#include "render/image_diff.hpp"

namespace fracture::app {

class CommandLine {
public:
  // `program`: argv[0], for the resume command a run prints.
  explicit CommandLine(const std::string& program);
  CommandLine(const CommandLine&) = delete;  // the options hold pointers into this object
  CommandLine& operator=(const CommandLine&) = delete;

  // Parses args (the program name first). Empty: go on and execute(). Otherwise the exit
  // code parsing ended with, its text already written: 0 after --help or --version (to
  // out), 2 for an unknown command or a bad option (to err, naming it).
  std::optional<int> parse(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
  // Runs the parsed command: its exit code, an Error's code (message on err), or 70
  // for anything else (an internal error).
  int execute(std::ostream& err);
  int threads() const { return threads_; }

private:
  CLI::App cli_{"fracture: brittle fracture after O'Brien and Hodgins (1999), from a scene file to frames"};
  int threads_ = 0;
  RunOptions run_;
  std::string checkScene_;
  TurntableOptions turn_;
  ContactSheetCommandOptions sheet_;
  std::string diffA_, diffB_;
  render::DiffOptions diff_;
  RenderOptions render_;
  StudyOptions study_;
  std::string plotFolder_;
  SweepOptions sweep_;
  CLI::App *runCmd_, *checkCmd_, *turnCmd_, *sheetCmd_, *diffCmd_, *renderCmd_, *studyCmd_, *plotCmd_, *sweepCmd_;
};

}  // namespace fracture::app
