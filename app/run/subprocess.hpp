#pragma once
// Runs an external program (ffmpeg, gnuplot) from an argument list, never through a
// shell: a path with spaces, quotes, `%` or non-ASCII characters reaches the program
// as one argument, and no file name can inject a command.
#include <optional>
#include <string>
#include <vector>

namespace fracture::app {

// The full path of `name` found on PATH (as execvp would find it), or nothing.
std::optional<std::string> findProgram(const std::string& name);

struct ProgramResult {
  int exitCode = -1;   // the program's exit status; -1 if it could not start or was killed
  std::string output;  // what it wrote to stdout and stderr, when captured
};

// Runs argv[0] (looked up on PATH) with the arguments argv[1..] and waits for it.
// `capture`: collect its stdout and stderr into `output`; otherwise both go to
// /dev/null (the caller reports failures in its own words).
ProgramResult runProgram(const std::vector<std::string>& argv, bool capture = false);

}  // namespace fracture::app
