#include "app/scene/output_spec.hpp"

#include <set>

namespace fracture::app {

std::string outputFormatNames() { return "png, ply, vtu, obj"; }

std::optional<std::string> parseOutputFormats(const std::vector<std::string>& words, OutputSpec& out) {
  if (words.empty()) return "must name at least one of " + outputFormatNames();
  OutputSpec s{false, false, false, false};
  std::set<std::string> seen;
  for (const std::string& w : words) {
    if (!seen.insert(w).second) return "names '" + w + "' twice";
    bool* flag = w == "png" ? &s.png : w == "ply" ? &s.ply : w == "vtu" ? &s.vtu : w == "obj" ? &s.obj : nullptr;
    if (!flag) return "'" + w + "' is not an output format; expected " + outputFormatNames();
    *flag = true;
  }
  out = s;
  return std::nullopt;
}

}  // namespace fracture::app
