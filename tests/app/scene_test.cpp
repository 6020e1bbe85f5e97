// The scene file parser (app/scene/scene.cpp) through the real executable and its
// loader: good scenes check clean, and each malformed value ends in exit 2 with a
// message naming file, line, key and what was expected. One section per part of the
// format, each in its own namespace (they were four files before the tests mirrored
// the sources).
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "app/scene/scene.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

// Shared by every section: a scratch folder of this process, and the executable.
namespace {
using fracture::test::runFracture;
using Result = fracture::test::CommandResult;

fs::path scratch() { return fracture::test::scratchFolder("scene_test"); }
}  // namespace

// ----------------------------------------------------------------------
// Malformed scenes: each must give its own message and exit code 2, through the real
// executable (so the CLI's error path is what is tested).
namespace bad_scene {

namespace {

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kGood = R"(name: ok
duration: 0.01
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

struct Case {
  const char* name;
  std::string scene;
  const char* expected;  // a substring of the message
};

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

}  // namespace

TEST(BadScene, GoodSceneChecksClean) {
  const fs::path dir = scratch();
  write(dir / "good.yaml", kGood);
  const Result r = runFracture("check " + (dir / "good.yaml").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
}

TEST(BadScene, EachMalformedInputNamesItsCauseAndExitsTwo) {
  const fs::path dir = scratch();
  write(dir / "bad.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 4 1 4\n3 1 0 4\n1\n2\n3\n4\n"
                         "0 0 0\n1 0 0\n0 1 0\n2 0 0\n$EndNodes\n$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 4\n$EndElements\n");
  write(dir / "range.node", "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n");
  write(dir / "range.ele", "1 4 0\n1 1 2 3 9\n");
  write(dir / "cube.node", "8 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 1 1 0\n4 0 0 1\n5 1 0 1\n6 0 1 1\n7 1 1 1\n");
  write(dir / "cube.ele", "5 4 0\n0 0 1 2 4\n1 3 1 7 2\n2 5 1 4 7\n3 6 2 7 4\n4 1 2 4 7\n");
  write(dir / "open.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\n");
  const std::string tetBody = std::string(kGood).substr(0, std::string(kGood).find("bodies:")) +
                              "bodies:\n  - shape: {type: mesh, path: PATH}\n    material: m\n";
  const std::vector<Case> cases = {
      {"syntax error", replace(kGood, "duration: 0.01", "duration: [0.01"), "YAML syntax error"},
      {"wrong type", replace(kGood, "duration: 0.01", "duration: soon"), "duration must be a finite number, got 'soon'"},
      {"unknown elastic model", replace(kGood, "density: 1000", "density: 1000, model: neo"),
       "materials.m.model must be stvk or stable_neo_hookean, got 'neo'"},
      {"negative density", replace(kGood, "density: 1000", "density: -3"), "materials.m.density must be > 0, got -3"},
      {"lambda below -2mu/3", replace(kGood, "lambda: 1.0e6", "lambda: -1.0e6"), "materials.m.lambda must exceed -2 mu / 3"},
      {"unknown key", replace(kGood, "duration: 0.01", "duraton: 0.01"), "unknown key duraton"},
      {"missing key", replace(kGood, "    material: m\n", ""), "missing required key bodies[0].material"},
      {"unknown material", replace(kGood, "material: m", "material: glass"), "names no material under materials: 'glass'"},
      {"missing mesh file", replace(tetBody, "PATH", "nowhere.msh"), "names a file that does not exist"},
      {"zero-volume element", replace(tetBody, "PATH", "bad.msh"), "element 1 is degenerate"},
      {"index out of range", replace(tetBody, "PATH", "range.node"), "refers to point 9"},
      {"open surface", replace(tetBody, "PATH}", "open.obj}\n    mesh_size: 0.1"), "the surface is not closed"},
      {"bad shape type", replace(kGood, "type: box", "type: teapot"), "bodies[0].shape.type must be one of"},
      {"huge number", replace(kGood, "duration: 0.01", "duration: 1e400"), "duration must be a finite number"},
      {"NaN", replace(kGood, "duration: 0.01", "duration: .nan"), "duration must be a finite number"},
      // A run of 1e100 steps never ends: the step count is bounded (kMaxSteps, 1e9).
      {"time step too small", replace(kGood, "duration: 0.01", "duration: 0.01\nintegrator: {time_step: 1e-300}"),
       "integrator.time_step gives more than a billion steps"},
      {"mesh scaled too small", replace(tetBody, "PATH}", "cube.node, scale: 1e-100}"),
       "the geometry is degenerate, not the time step or the integrator"},
      {"thin bowl wall", replace(kGood, "type: box, size: [0.1, 0.1, 0.1]", "type: bowl, radius: 0.1, thickness: 0.2"),
       "thickness must be less than the radius"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path scene = dir / ("case" + std::to_string(i) + ".yaml");
    write(scene, cases[i].scene);
    const Result r = runFracture("check " + scene.string());
    EXPECT_EQ(r.exitCode, 2) << cases[i].name << ": " << r.output;
    EXPECT_NE(r.output.find(cases[i].expected), std::string::npos)
        << cases[i].name << ": expected '" << cases[i].expected << "' in: " << r.output;
    // Errors point at the scene file (or the mesh file) with a position.
    EXPECT_NE(r.output.find("fracture: "), std::string::npos) << cases[i].name;
  }
}

TEST(BadScene, LineAndColumnPointAtTheOffendingValue) {
  const fs::path dir = scratch();
  write(dir / "neg.yaml", replace(kGood, "density: 1000", "density: -3"));
  const Result r = runFracture("check " + (dir / "neg.yaml").string());
  // The material is on line 4; "density: -3" puts the value at column 42.
  EXPECT_NE(r.output.find("neg.yaml:4:42: materials.m.density must be > 0, got -3"), std::string::npos) << r.output;
}
}  // namespace bad_scene

// ----------------------------------------------------------------------
// The three ways a scene gives a material's toughness (docs/toughness.md): exactly one of
// toughness (N), strength (Pa) or fracture_energy (J/m^2); anything else is an error
// naming file, line, key and what was expected, with exit code 2.
namespace toughness_keys {

namespace {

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
           Bad{", toughness: 33.1, toughness_field: {}",
               "a toughness field needs spread (a random field), weak_planes, polylines, boxes or surface_factor"},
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
}  // namespace toughness_keys

// ----------------------------------------------------------------------
// The crack-front keys of a scene's `fracture` section (docs/crack_fronts.md): read into
// the fracture settings, and bad values named with file, line, key and exit code 2.
namespace crack_front_keys {

namespace {

std::string scene(const std::string& fracture) {
  return "name: t\nduration: 0.01\nmaterials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000, toughness: 10}\n"
         "bodies:\n  - shape: {type: box, size: [0.1, 0.1, 0.1]}\n    mesh_size: 0.05\n    material: m\n"
         "fracture: {" + fracture + "}\n";
}

TEST(CrackFrontKeys, AreReadWithThePapersDefaults) {
  const fracture::app::Scene none = fracture::app::parseScene(scene(""), "t.yaml");
  EXPECT_EQ(none.fracture.initiationFactor, 1.0);
  EXPECT_EQ(none.fracture.regrowthPasses, 0);
  const fracture::app::Scene set = fracture::app::parseScene(scene("initiation_factor: 1.5, regrowth_passes: 4"), "t.yaml");
  EXPECT_EQ(set.fracture.initiationFactor, 1.5);
  EXPECT_EQ(set.fracture.regrowthPasses, 4);
}

TEST(CrackFrontKeys, BadValuesNameFileLineKeyAndExitTwo) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_crack_front_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& [keys, expected] : {
           std::pair<std::string, std::string>{"initiation_factor: 0.5", "t.yaml:9:"},
           {"initiation_factor: 0.5", "fracture.initiation_factor must be at least 1"},
           {"regrowth_passes: -1", "fracture.regrowth_passes"},
           {"regrowth_passes: 1.5", "fracture.regrowth_passes"},
       }) {
    std::ofstream(dir / "t.yaml") << scene(keys);
    const fracture::test::CommandResult r = fracture::test::runFracture("check " + (dir / "t.yaml").string());
    EXPECT_EQ(r.exitCode, 2) << keys << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected '" << expected << "' in: " << r.output;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crack_front_keys

// ----------------------------------------------------------------------
// integrator.mass_scaling (sim/mass_scaling.hpp) through the real executable: the
// default, `off`, a map of settings, and bad values (exit 2, the key named).
namespace mass_scaling_keys {

namespace {

const char* kScene = R"(name: ok
duration: 0.01
INTEGRATOR
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

fracture::test::CommandResult check(const std::string& integrator) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_mass_scaling_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = kScene;
  text.replace(text.find("INTEGRATOR"), 10, integrator);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << text;
  return fracture::test::runFracture("check " + scene.string());
}

TEST(MassScalingScene, DefaultsToHalfTheFirstStepAndOnePercent) {
  const auto r = check("");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(0.5 of the first), at most 0.01 of each body's mass added; added now 0 kg"),
            std::string::npos)
      << r.output;
}

TEST(MassScalingScene, OffAndSettingsAreRead) {
  auto r = check("integrator: {mass_scaling: off}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("mass scaling: off"), std::string::npos) << r.output;
  r = check("integrator: {mass_scaling: {target_fraction: 0.25, max_added_mass: 0.02}}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(0.25 of the first), at most 0.02 of each"), std::string::npos) << r.output;
  // Above 1: a longer step than the mesh as meshed allows, by mass at the start.
  r = check("integrator: {mass_scaling: {target_fraction: 4}}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(4 of the first)"), std::string::npos) << r.output;
}

TEST(MassScalingScene, BadValuesNameTheKeyAndExitTwo) {
  const std::pair<const char*, const char*> cases[] = {
      {"integrator: {mass_scaling: maybe}", "integrator.mass_scaling must be true or false"},
      {"integrator: {mass_scaling: {target_fraction: -1}}", "target_fraction must be > 0"},
      {"integrator: {mass_scaling: {max_added_mass: 5}}", "max_added_mass must be a fraction"},
      {"integrator: {mass_scaling: {budget: 0.1}}", "unknown key"},
  };
  for (const auto& [yaml, expected] : cases) {
    const auto r = check(yaml);
    EXPECT_EQ(r.exitCode, 2) << yaml << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << yaml << ": " << r.output;
  }
}

TEST(ContactBoundScene, InReachIsReadAndReportedAndABadValueNamesTheKey) {
  // The key's two values, read and reported by `fracture check`, the default (in_reach),
  // and a bad one (exit 2, the key and what was expected named).
  auto r = check("");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("contact rows in reach (integrator.contact_bound: in_reach)"), std::string::npos) << r.output;
  r = check("integrator: {contact_bound: in_reach}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("contact rows in reach (integrator.contact_bound: in_reach)"), std::string::npos) << r.output;
  r = check("integrator: {contact_bound: everywhere}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.find("contact rows in reach"), std::string::npos) << r.output;
  r = check("integrator: {contact_bound: nearby}");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("integrator.contact_bound must be everywhere or in_reach, got 'nearby'"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace mass_scaling_keys
