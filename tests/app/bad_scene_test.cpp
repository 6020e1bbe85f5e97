// Malformed scenes: each must give its own message and exit code 2, through the real
// executable (so the CLI's error path is what is tested).
#include <gtest/gtest.h>

#include "support/run_fracture.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

using fracture::test::runFracture;
using Result = fracture::test::CommandResult;

fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("fracture_bad_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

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
