#include "app/scene/scalar_number.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace fracture::app {

bool parseScalarNumber(const std::string& text, double& out, bool allowInfinity) {
  std::string t = text;
  std::string lower;
  for (char c : t) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".inf" || lower == "inf" || lower == "+.inf" || lower == "infinity") {
    if (!allowInfinity) return false;
    out = std::numeric_limits<double>::infinity();
    return true;
  }
  if (t.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return false;
  out = v;
  return true;
}

std::string shortNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace fracture::app
