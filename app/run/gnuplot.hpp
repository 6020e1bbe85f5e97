#pragma once
// Writing gnuplot scripts that any text can go into.
#include <string>

namespace fracture::app {

// A gnuplot single-quoted string: inside one, a quote is written twice and nothing
// else is special, so any path or name (spaces, `%`, `"`, non-ASCII) goes in as it is.
inline std::string gnuplotQuoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace fracture::app
