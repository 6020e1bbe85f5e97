#pragma once
// Typed reading of a YAML mapping with errors a user can act on:
//   scene.yaml:14:7: materials.glass.density must be > 0, got -3
// Every key read is recorded; finish() rejects the keys nobody asked for.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::app {

// "file:line:column" of a node (yaml-cpp marks are 0-based; an empty mark gives the file).
std::string location(const std::string& file, const YAML::Node& node);
[[noreturn]] void failAt(const std::string& file, const YAML::Node& node, const std::string& message);

class MapReader {
public:
  // `path` is the key path of this mapping ("bodies[0].shape"), empty at the top.
  MapReader(const std::string& file, YAML::Node node, std::string path);

  bool has(const std::string& key) const;
  // Marks a key as known without reading it (for keys handled elsewhere or absent).
  void allow(const std::string& key) { read_.insert(key); }
  YAML::Node node() const { return node_; }
  YAML::Node get(const std::string& key);  // required
  std::string keyPath(const std::string& key) const;
  const std::string& file() const { return file_; }
  std::string where() const { return location(file_, node_); }
  [[noreturn]] void fail(const std::string& key, const std::string& message);

  // Numbers: finite unless allowInfinity; NaN never.
  double number(const std::string& key);
  double number(const std::string& key, double fallback);
  double positive(const std::string& key);
  double positive(const std::string& key, double fallback);
  double nonNegative(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback, int min, int max);
  double numberOrInfinity(const std::string& key, double fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  bool boolean(const std::string& key, bool fallback);
  sim::Vec3 vec3(const std::string& key);
  sim::Vec3 vec3(const std::string& key, const sim::Vec3& fallback);
  // A required list of points [[x, y, z], ...]; errors name the item ("points[2][1]").
  std::vector<sim::Vec3> vec3List(const std::string& key);
  MapReader map(const std::string& key);
  // Elements of a required sequence.
  std::vector<YAML::Node> sequence(const std::string& key);

  // Errors on any key that was not read, naming the keys this mapping allows.
  void finish() const;

private:
  double parseNumber(const YAML::Node& n, const std::string& key, bool allowInfinity);
  sim::Vec3 parseVec3(const YAML::Node& n, const std::string& key);
  void refuseRepeatedKeys() const;
  std::string file_;
  YAML::Node node_;
  std::string path_;
  std::set<std::string> read_;
};

std::string describe(const YAML::Node& n);  // "a mapping", "'abc'", ...

}  // namespace fracture::app
