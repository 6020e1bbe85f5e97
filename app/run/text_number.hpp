#pragma once
// Numbers in the text mesh files (PLY, OBJ, VTU): the shortest text that reads back to
// the same double (std::to_chars), so a reader gets the simulation's bits.
#include <charconv>
#include <string>

namespace fracture::app {

template <class T>
void appendNumber(std::string& out, T value, char after = ' ') {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, value);
  out.append(b, r.ptr);
  out += after;
}

}  // namespace fracture::app
