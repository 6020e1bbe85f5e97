// Issue 22's hostile inputs through the real executable: each must end in exit 2 with
// a message naming the file, line, key or body and what was expected, promptly (no
// gmsh run of terabytes, no endless run). The scene-only ones are also kept under
// tests/fuzz/regressions/ and replayed in-process by fuzz_regression_test.cpp.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

using fracture::test::runFracture;

fs::path scratch() { return fracture::test::scratchFolder("hostile"); }

std::string scene(const std::string& body, const std::string& extra = "") {
  return "duration: 0.01\n" + extra + "materials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}\nbodies:\n" + body;
}

struct Case {
  const char* name;
  std::string scene;
  std::vector<std::string> args;  // after the scene path; empty: `check`
  const char* expected;
};

}  // namespace

TEST(HostileInput, EachEndsInExitTwoNamingItsCause) {
  const fs::path dir = scratch();
  const std::string rock = "  - name: rock\n    shape: {type: box, size: [1, 1, 1]}\n    mesh_size: MESH\n    material: m\n";
  const auto withMesh = [&](const std::string& h) { return rock.substr(0, rock.find("MESH")) + h + "\n    material: m\n"; };
  const std::vector<Case> cases = {
      // items 1-2: 2.45 GB and growing at 120 s before; now refused before gmsh starts
      {"mesh_size 1e-4 on a 1 m box", scene(withMesh("1e-4")), {},
       "body 'rock': mesh_size 0.0001 m on its volume of 1 m^3 makes about 4.5e+12 elements"},
      {"over limits.max_elements", scene(withMesh("0.05"), "limits: {max_elements: 1000}\n"), {},
       "over limits.max_elements of 1000 elements: give a mesh_size of at least 0.165"},
      // item 11: ran without limit and printed nothing
      {"turntable --time 1e308", scene(withMesh("0.5")), {"turntable", "--time", "1e308"},
       "--time 1e+308 is past the duration of "},
      {"turntable --time past the duration", scene(withMesh("0.5")), {"turntable", "--time", "0.02"},
       ".yaml, 0.01 s: give at most that"},
      // item 5: a slab 1.4 mm into the floor gained about 3 kJ; bodies inside each other
      {"slab in the floor",
       scene("  - name: slab\n    shape: {type: box, size: [0.2, 0.2, 0.02]}\n    position: [0, 0, 0.0086]\n"
             "    mesh_size: 0.02\n    material: m\n", "obstacles:\n  - {type: plane}\n"),
       {}, "body 'slab' starts 0.0014 m deep in the plane obstacles[0]"},
      {"bodies inside each other",
       scene("  - name: a\n    shape: {type: box, size: [0.1, 0.1, 0.1]}\n    mesh_size: 0.05\n    material: m\n"
             "  - name: b\n    shape: {type: box, size: [0.1, 0.1, 0.1]}\n    position: [0.05, 0, 0]\n"
             "    mesh_size: 0.05\n    material: m\n"),
       {}, "body 'b' starts inside body 'a'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path file = dir / ("case" + std::to_string(i) + ".yaml");
    std::ofstream(file) << cases[i].scene;
    std::vector<std::string> args = {cases[i].args.empty() ? "check" : cases[i].args[0], file.string()};
    if (!cases[i].args.empty()) args.insert(args.end(), cases[i].args.begin() + 1, cases[i].args.end());
    const auto r = runFracture(args);
    EXPECT_EQ(r.exitCode, 2) << cases[i].name << ": " << r.output;
    EXPECT_NE(r.output.find(cases[i].expected), std::string::npos)
        << cases[i].name << ": expected '" << cases[i].expected << "' in: " << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << cases[i].name << ": names no file";
  }
  fs::remove_all(dir);
}

// Half of each box overlaps the other: 0.05 x 0.1 x 0.1 = 5e-4 m^3, 50% (the overlap of
// two exact box meshes is exact to rounding). Stacked, touching boxes on the floor are
// a contact-free start and check clean.
TEST(HostileInput, OverlapIsMeasuredAndTouchingIsAllowed) {
  const fs::path dir = scratch();
  const std::string box = "    shape: {type: box, size: [0.1, 0.1, 0.1]}\n    mesh_size: 0.05\n    material: m\n";
  std::ofstream(dir / "half.yaml") << scene("  - name: a\n" + box + "  - name: b\n    position: [0.05, 0, 0]\n" + box);
  auto r = runFracture({"check", (dir / "half.yaml").string()});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("they overlap by 0.0005 m^3, 50% of the smaller"), std::string::npos) << r.output;
  std::ofstream(dir / "stack.yaml") << scene("  - name: a\n    position: [0, 0, 0.05]\n" + box +
                                                 "  - name: b\n    position: [0.02, 0, 0.15]\n" + box,
                                             "obstacles:\n  - {type: plane}\n");
  r = runFracture({"check", (dir / "stack.yaml").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  fs::remove_all(dir);
}

// Item 5 for a triangle-mesh obstacle (issue 22): a 0.2 m cube written as an OBJ, and a
// 0.1 m box whose near face is 0.03 m inside it. The start check measures a node's depth
// by the mesh's signed distance, so the deepest node (the near face, x = 0.07) is 0.03 m
// deep, exact to rounding for a planar face. Moved 1 mm clear of the cube, it checks clean.
TEST(HostileInput, BodyStartingInsideAMeshObstacleIsRefusedWithItsDepth) {
  const fs::path dir = scratch();
  std::ofstream(dir / "cube.obj") << "v -0.1 -0.1 -0.1\nv 0.1 -0.1 -0.1\nv 0.1 0.1 -0.1\nv -0.1 0.1 -0.1\n"
                                     "v -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv 0.1 0.1 0.1\nv -0.1 0.1 0.1\n"
                                     "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                                     "f 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  const auto withBodyAt = [&](const std::string& x) {
    return scene("  - name: rock\n    shape: {type: box, size: [0.1, 0.1, 0.1]}\n    position: [" + x +
                     ", 0, 0]\n    mesh_size: 0.05\n    material: m\n",
                 "gravity: [0, 0, 0]\nobstacles:\n  - {type: mesh, name: block, path: cube.obj, position: [0, 0, 0]}\n");
  };
  std::ofstream(dir / "inside.yaml") << withBodyAt("0.12");
  auto r = runFracture({"check", (dir / "inside.yaml").string()});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("body 'rock' starts 0.03 m deep in the obstacle 'block' (obstacles[0]"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find((dir / "inside.yaml").string()), std::string::npos) << r.output;
  std::ofstream(dir / "clear.yaml") << withBodyAt("0.151");
  r = runFracture({"check", (dir / "clear.yaml").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;
  fs::remove_all(dir);
}
