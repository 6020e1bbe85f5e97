#pragma once
// Reads a file the project wrote with a real third-party reader in Python (meshio, VTK),
// run from an argument list (app/run/subprocess.hpp). The Debian interpreter comes first:
// a python3 earlier on PATH (pyenv, a venv) may not see the python3-meshio and
// python3-vtk9 packages.
#include <optional>
#include <string>
#include <vector>

#include "app/run/subprocess.hpp"

namespace fracture::test {

// An interpreter that imports `module`, or nothing (the caller skips, saying which
// package to install).
inline std::optional<std::string> pythonWith(const std::string& module) {
  for (const char* python : {"/usr/bin/python3", "python3"})
    if (app::findProgram(python) && app::runProgram({python, "-c", "import " + module}).exitCode == 0) return python;
  return std::nullopt;
}

// Runs `code` (a Python program) with `args` in sys.argv[1:]; exit code and output.
inline app::ProgramResult runPython(const std::string& python, const std::string& code,
                                    const std::vector<std::string>& args) {
  std::vector<std::string> argv = {python, "-c", code};
  argv.insert(argv.end(), args.begin(), args.end());
  return app::runProgram(argv, true);
}

}  // namespace fracture::test
