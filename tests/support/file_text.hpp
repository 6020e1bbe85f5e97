#pragma once
// The whole of a file as bytes, for tests that compare what a run wrote ("" when the
// file cannot be read: the comparison then fails on its own, naming the file).
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fracture::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace fracture::test
