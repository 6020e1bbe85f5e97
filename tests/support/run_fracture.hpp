#pragma once
// Runs the real `fracture` executable with arguments, through no shell (an argument
// list, app/subprocess); returns its exit code and everything it printed (stdout and
// stderr together).
#include <sstream>
#include <string>
#include <vector>

#include "app/run/subprocess.hpp"

namespace fracture::test {

struct CommandResult {
  int exitCode;
  std::string output;
};

inline CommandResult runFracture(std::vector<std::string> args) {
  args.insert(args.begin(), FRACTURE_BINARY);
  const app::ProgramResult r = app::runProgram(args, true);
  return {r.exitCode, r.output};
}

// `args` split at spaces: for the tests' own temporary paths, which hold none.
inline CommandResult runFracture(const std::string& args) {
  std::vector<std::string> words;
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  return runFracture(std::move(words));
}

}  // namespace fracture::test
