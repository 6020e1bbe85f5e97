#pragma once
// A folder for a test's files, <temp>/fracture_<name>_<pid>: one per test process, so
// ctest -j runs of the same executable never share one. `scratchFolder` keeps what is
// already there (tests that call it again for each file they write);
// `freshScratchFolder` empties it first (tests that check what a run left behind).
#include <unistd.h>

#include <filesystem>
#include <string>

namespace fracture::test {

inline std::filesystem::path scratchFolder(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("fracture_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

inline std::filesystem::path freshScratchFolder(const std::string& name) {
  std::filesystem::remove_all(scratchFolder(name));
  return scratchFolder(name);
}

}  // namespace fracture::test
