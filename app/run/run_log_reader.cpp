#include "app/run/run_log_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>

#include "sim/error.hpp"

namespace fracture::app {

namespace {

// A number the log wrote with jsonNumber (null, for a non-finite value, is refused).
double number(const YAML::Node& n) {
  if (!n || !n.IsScalar()) throw YAML::Exception(YAML::Mark::null_mark(), "expected a number");
  const std::string& text = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw YAML::Exception(YAML::Mark::null_mark(), "expected a number, got " + text);
  return v;
}

LoggedFrame frameOf(const YAML::Node& line) {
  LoggedFrame f;
  f.frame = line["frame"].as<int>();
  f.time = number(line["time"]);
  for (const YAML::Node& o : line["obstacles"]) {
    RunLog::Extra::ObstaclePose pose;
    pose.name = o["name"].as<std::string>();
    const YAML::Node p = o["position"], q = o["orientation"];
    pose.position = sim::Vec3(number(p[0]), number(p[1]), number(p[2]));
    pose.orientation = Eigen::Quaterniond(number(q[0]), number(q[1]), number(q[2]), number(q[3]));
    f.obstacles.push_back(std::move(pose));
  }
  return f;
}

}  // namespace

std::vector<LoggedFrame> readLoggedFrames(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw inputError(path + ": cannot read the run log");
  std::vector<LoggedFrame> frames;
  int lineNo = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    if (line.rfind("{\"frame\":", 0) != 0) continue;  // the header and a stop line
    try {
      frames.push_back(frameOf(YAML::Load(line)));
    } catch (const YAML::Exception& e) {
      throw inputError(path + ":" + std::to_string(lineNo) + ": a frame line without its time or obstacle poses (" +
                       e.msg + ")");
    }
  }
  return frames;
}

}  // namespace fracture::app
