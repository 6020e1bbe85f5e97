// libFuzzer target: each input is a TetGen .node and .ele pair, joined by a line
// "@ele"; it must load or end in the one input error with a message (fuzz_entry.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fracture::fuzz::expectLoadOrInputError([&] { fracture::fuzz::loadTetGenText(text); });
  return 0;
}
