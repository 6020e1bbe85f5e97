// libFuzzer target: each input is a command line, one argument per line; it is parsed
// (never run) and must parse, end in --help/--version, or be refused with a message
// (fuzz_entry.hpp). Covers the option values of every command.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fracture::fuzz::expectLoadOrInputError([&] { fracture::fuzz::parseCommandLineText(text); });
  return 0;
}
