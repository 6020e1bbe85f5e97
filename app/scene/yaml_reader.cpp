#include "app/scene/yaml_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>

#include "app/scene/scalar_number.hpp"
#include "sim/error.hpp"

namespace fracture::app {

std::string location(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0 || m.is_null()) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void failAt(const std::string& file, const YAML::Node& node, const std::string& message) {
  throw inputError(location(file, node) + ": " + message);
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing";
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "an undefined value";
  }
}

MapReader::MapReader(const std::string& file, YAML::Node node, std::string path)
    : file_(file), node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) {
    throw inputError(location(file_, node_) + ": " + (path_.empty() ? std::string("the scene") : path_) +
                     " must be a mapping of keys to values, got " + describe(node_));
  }
  refuseRepeatedKeys();
}

// yaml-cpp keeps every pair of a mapping but finds only the first of a repeated key,
// so `density: 1000` then `density: 3000` would silently mean 1000.
void MapReader::refuseRepeatedKeys() const {
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) continue;
    const auto [at, inserted] = seen.emplace(it->first.Scalar(), it->first.Mark());
    if (!inserted)
      failAt(file_, it->first, keyPath(it->first.Scalar()) + " is given twice (first on line " +
                                   std::to_string(at->second.line + 1) + "); give each key once");
  }
}

std::string MapReader::keyPath(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool MapReader::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

void MapReader::fail(const std::string& key, const std::string& message) {
  const YAML::Node n = node_[key];
  failAt(file_, n ? n : node_, keyPath(key) + " " + message);
}

YAML::Node MapReader::get(const std::string& key) {
  read_.insert(key);
  const YAML::Node n = node_[key];
  if (!n) failAt(file_, node_, "missing required key " + keyPath(key));
  return n;
}

double MapReader::parseNumber(const YAML::Node& n, const std::string& key, bool allowInfinity) {
  double v = 0;
  if (!n.IsScalar() || !parseScalarNumber(n.Scalar(), v, allowInfinity))
    failAt(file_, n, keyPath(key) + (allowInfinity ? " must be a number or .inf, got " : " must be a finite number, got ") +
                         describe(n));
  return v;
}

double MapReader::number(const std::string& key) { return parseNumber(get(key), key, false); }

double MapReader::number(const std::string& key, double fallback) {
  read_.insert(key);
  return has(key) ? parseNumber(node_[key], key, false) : fallback;
}

double MapReader::numberOrInfinity(const std::string& key, double fallback) {
  read_.insert(key);
  return has(key) ? parseNumber(node_[key], key, true) : fallback;
}

double MapReader::positive(const std::string& key) {
  const double v = number(key);
  if (!(v > 0)) failAt(file_, node_[key], keyPath(key) + " must be > 0, got " + node_[key].Scalar());
  return v;
}

double MapReader::positive(const std::string& key, double fallback) {
  if (!has(key)) {
    read_.insert(key);
    return fallback;
  }
  return positive(key);
}

double MapReader::nonNegative(const std::string& key, double fallback) {
  const double v = number(key, fallback);
  if (v < 0) failAt(file_, node_[key], keyPath(key) + " must be >= 0, got " + node_[key].Scalar());
  return v;
}

int MapReader::integer(const std::string& key, int fallback, int min, int max) {
  read_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  const double v = parseNumber(n, key, false);
  if (v != std::floor(v) || v < min || v > max)
    failAt(file_, n, keyPath(key) + " must be a whole number from " + std::to_string(min) + " to " +
                         std::to_string(max) + ", got " + describe(n));
  return static_cast<int>(v);
}

std::string MapReader::string(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) failAt(file_, n, keyPath(key) + " must be a string, got " + describe(n));
  return n.Scalar();
}

std::string MapReader::string(const std::string& key, const std::string& fallback) {
  read_.insert(key);
  return has(key) ? string(key) : fallback;
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  read_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "yes" || s == "on") return true;
    if (s == "false" || s == "no" || s == "off") return false;
  }
  failAt(file_, n, keyPath(key) + " must be true or false, got " + describe(n));
}

sim::Vec3 MapReader::vec3(const std::string& key) { return parseVec3(get(key), key); }

sim::Vec3 MapReader::parseVec3(const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() != 3)
    failAt(file_, n, keyPath(key) + " must be a list of three numbers [x, y, z], got " + describe(n));
  sim::Vec3 v;
  for (int i = 0; i < 3; ++i) v[i] = parseNumber(n[i], key + "[" + std::to_string(i) + "]", false);
  return v;
}

sim::Vec3 MapReader::vec3(const std::string& key, const sim::Vec3& fallback) {
  read_.insert(key);
  return has(key) ? vec3(key) : fallback;
}

std::vector<sim::Vec3> MapReader::vec3List(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) failAt(file_, n, keyPath(key) + " must be a list of points [x, y, z], got " + describe(n));
  std::vector<sim::Vec3> points;
  for (std::size_t i = 0; i < n.size(); ++i) points.push_back(parseVec3(n[i], key + "[" + std::to_string(i) + "]"));
  return points;
}

MapReader MapReader::map(const std::string& key) { return MapReader(file_, get(key), keyPath(key)); }

std::vector<YAML::Node> MapReader::sequence(const std::string& key) {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) failAt(file_, n, keyPath(key) + " must be a list, got " + describe(n));
  return std::vector<YAML::Node>(n.begin(), n.end());
}

void MapReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (!read_.count(key)) {
      std::ostringstream s;
      s << "unknown key " << keyPath(key) << "; expected one of:";
      for (const auto& k : read_) s << " " << k;
      failAt(file_, it->first, s.str());
    }
  }
}

}  // namespace fracture::app
