// The three ways a scene gives a material's toughness (docs/toughness.md): exactly one of
// toughness (N), strength (Pa) or fracture_energy (J/m^2); anything else is an error
// naming file, line, key and what was expected, with exit code 2.
#include <gtest/gtest.h>

#include "support/run_fracture.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using fracture::test::runFracture;
using Result = fracture::test::CommandResult;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("fracture_toughness_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// A box of clay whose material mapping ends with `keys`.
std::string scene(const std::string& keys) {
  return "name: t\nduration: 0.01\nmaterials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000" + keys +
         "}\nbodies:\n  - shape: {type: box, size: [0.1, 0.1, 0.1]}\n    mesh_size: 0.05\n    material: m\n";
}

Result check(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / (name + ".yaml");
  std::ofstream(p) << text;
  return runFracture("check " + p.string());
}

TEST(ToughnessScene, EachKindChecksAndReportsItsNodeThresholds) {
  struct Good {
    const char* keys;
    const char* expected;
  };
  for (const Good& g : {Good{", toughness: 33.1", "toughness 33.1 N at every node (the paper's)"},
                        Good{", strength: 2.0e5", "strength 200000 Pa"},
                        Good{", fracture_energy: 40", "fracture_energy 40 J/m^2"}}) {
    const Result r = check("good", scene(g.keys));
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find(g.expected), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("node thresholds tau_n"), std::string::npos) << r.output;
  }
  const Result none = check("none", scene(""));
  EXPECT_EQ(none.exitCode, 0) << none.output;
  EXPECT_NE(none.output.find("unbreakable"), std::string::npos) << none.output;
}

TEST(ToughnessScene, BadToughnessNamesFileLineKeyAndExitsTwo) {
  struct Bad {
    const char* keys;
    const char* expected;
  };
  // The material is on line 4; the column is that of the offending value.
  for (const Bad& b : {
           Bad{", toughness: 33.1, strength: 2.0e5",
               "t.yaml:4:75: materials.m.strength cannot be given together with toughness: give one of "
               "toughness (N, the paper's), strength (Pa) or fracture_energy (J/m^2)"},
           Bad{", strength: 2.0e5, fracture_energy: 40", "materials.m.fracture_energy cannot be given together with strength"},
           Bad{", strength: -2.0e5", "t.yaml:4:58: materials.m.strength must be > 0 (or .inf for unbreakable), got -2.0e5"},
           Bad{", fracture_energy: 0", "materials.m.fracture_energy must be > 0"},
           Bad{", strength: strong", "materials.m.strength must be a number or .inf, got 'strong'"},
           Bad{", strenght: 2.0e5", "unknown key materials.m.strenght; expected one of: density fracture_energy lambda model mu phi psi strength toughness toughness_field"},
       }) {
    const Result r = check("t", scene(b.keys));
    EXPECT_EQ(r.exitCode, 2) << b.keys << ": " << r.output;
    EXPECT_NE(r.output.find(b.expected), std::string::npos) << "expected '" << b.expected << "' in: " << r.output;
  }
}

// A toughness field (sim/toughness_field.hpp) is read from the material and reported by
// `fracture check`, its node thresholds varying around the material's; bad fields name
// the file, line, key and exit 2.
TEST(ToughnessScene, ToughnessFieldIsReadCheckedAndReported) {
  const Result r = check("field", scene(", toughness: 33.1, toughness_field: {spread: 0.2, correlation_length: 0.02, "
                                        "seed: 4, weak_planes: [{point: [0, 0, 0], normal: [0, 0, 1], width: 0.01, "
                                        "factor: 0.5}]}"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("toughness 33.1 N (the paper's), times a toughness field (random: spread 0.2, correlation "
                          "length 0.02 m, seed 4; 1 weak plane)"),
            std::string::npos)
      << r.output;
  struct Bad {
    const char* keys;
    const char* expected;
  };
  for (const Bad& b : {
           Bad{", toughness: 33.1, toughness_field: {spread: 0.2}", "materials.m.toughness_field.correlation_length"},
           Bad{", toughness: 33.1, toughness_field: {}", "a toughness field needs spread (a random field) or weak_planes"},
           Bad{", toughness_field: {spread: 0.2, correlation_length: 0.02}", "materials.m.toughness_field varies a toughness"},
           Bad{", toughness: 33.1, toughness_field: {weak_planes: [{point: [0, 0, 0], normal: [0, 0, 0], width: 0.01, "
               "factor: 0.5}]}",
               "materials.m.toughness_field.weak_planes[0].normal must not be the zero vector"},
           Bad{", toughness: 33.1, toughness_field: {spread: 0.2, correlation_length: 0.02, sead: 4}",
               "unknown key materials.m.toughness_field.sead"},
       }) {
    const Result bad = check("t", scene(b.keys));
    EXPECT_EQ(bad.exitCode, 2) << b.keys << ": " << bad.output;
    EXPECT_NE(bad.output.find(b.expected), std::string::npos) << "expected '" << b.expected << "' in: " << bad.output;
  }
}

}  // namespace
