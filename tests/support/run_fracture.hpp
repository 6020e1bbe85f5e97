#pragma once
// Runs the real `fracture` executable with arguments; returns its exit code and
// everything it printed (stdout and stderr together).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace fracture::test {

struct CommandResult {
  int exitCode;
  std::string output;
};

inline CommandResult runFracture(const std::string& args) {
  const std::string cmd = std::string(FRACTURE_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf;
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

}  // namespace fracture::test
