#include "app/sweep/run_summary.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "app/run/output_folder.hpp"

namespace fracture::app {

RunSummary readRunSummary(const std::string& dir) {
  RunSummary s;
  std::ifstream in(std::filesystem::path(dir) / kRunLogFile);
  std::string line, lastFrame, stop;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.rfind("{\"scene\":", 0) == 0) header = true;
    if (line.rfind("{\"frame\":", 0) == 0) lastFrame = line, stop.clear();
    if (line.rfind("{\"stopped\":", 0) == 0) stop = line;
  }
  if (!header) return s;
  s.present = true;
  try {  // one JSON object a line: yaml-cpp reads JSON
    if (!lastFrame.empty()) {
      const YAML::Node f = YAML::Load(lastFrame);
      s.lastFrame = f["frame"].as<int>();
      s.time = f["time"].as<double>();
      s.steps = f["steps"].as<long long>();
      s.fragments = f["fragments"].as<int>();
      s.totalEnergy = f["total"].IsNull() ? std::numeric_limits<double>::quiet_NaN() : f["total"].as<double>();
      if (f["state"]) s.state = f["state"].as<std::string>();
      double total = 0;
      for (const YAML::Node& v : f["fragment_volumes"]) total += v.as<double>();
      for (const YAML::Node& v : f["fragment_volumes"])
        s.piecesOverOnePercent += total > 0 && v.as<double>() >= 0.01 * total;
    }
    if (!stop.empty()) {
      const YAML::Node st = YAML::Load(stop);
      s.stopped = true;
      s.stopReason = st["stopped"].as<std::string>();
      s.stopExitCode = st["exit_code"].as<int>();
    }
  } catch (const YAML::Exception&) {
    s.present = false;  // a log no run wrote: as if there were none
  }
  return s;
}

}  // namespace fracture::app
