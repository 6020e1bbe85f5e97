// libFuzzer target: each input is a scene file (YAML) whose bodies are tetrahedral
// files; it is built into a world (obstacles, contacts, the start-overlap check) and
// stepped a little, and must run, stop as unstable with a cause, or end in the input
// error with a message (fuzz_entry.hpp). Covers the obstacle list past its loader.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fracture::fuzz::expectLoadOrInputError([&] { fracture::fuzz::buildAndStepSceneText(text); }, true);
  return 0;
}
