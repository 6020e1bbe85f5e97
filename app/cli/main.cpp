// fracture: scene file in, simulated and rendered brittle fracture out
// (app/cli/command_line.hpp holds the commands and their options).
#include <tbb/global_control.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/command_line.hpp"

int main(int argc, char** argv) {
  fracture::app::CommandLine line(argv[0]);
  if (const auto code = line.parse(std::vector<std::string>(argv, argv + argc), std::cout, std::cerr)) return *code;
  std::unique_ptr<tbb::global_control> limit;
  if (line.threads() > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, line.threads());
  return line.execute(std::cerr);
}
