// Hostile inputs kept from fuzzing (tests/fuzz/regressions/) and the hostile seeds
// the fuzzers start from (tests/fuzz/seeds/): each is replayed through the same entry
// point its fuzz target uses (tests/fuzz/fuzz_entry.hpp) and must end in the one
// input error with its expected message; the scenes also through the real CLI,
// which must exit 2.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "fuzz/fuzz_entry.hpp"
#include "support/run_fracture.hpp"
#include "support/file_text.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kFuzzDir = fs::path(FRACTURE_SOURCE_DIR) / "tests" / "fuzz";

// folder/file -> a substring of the expected message. Every file under regressions/
// must be listed; seeds not listed here are valid inputs that must load.
const std::map<std::string, std::string> kExpected = {
    // regressions: found by fuzzing or by hand, crashed or hung before the fix
    {"regressions/scene/csg_self_alias.yaml", "shapes nest deeper than 32 levels"},
    {"regressions/scene/csg_billion_laughs.yaml", "the scene has more than 10000 shapes"},
    {"regressions/scene/frames_overflow.yaml", "times frame_rate gives more than a million frames"},
    {"regressions/scene/time_step_tiny.yaml", "integrator.time_step gives more than a billion steps"},
    // issue 22: hostile inputs a new user wrote from the README
    {"regressions/scene/duplicate_top_key.yaml", ".yaml:9:1: duration is given twice (first on line 2)"},
    {"regressions/scene/duplicate_material_key.yaml", ":7:5: materials.m.density is given twice (first on line 6)"},
    {"regressions/scene/duplicate_body_key.yaml", ":9:5: bodies[0].velocity is given twice (first on line 7)"},
    {"regressions/scene/duplicate_material_name.yaml", ":4:3: materials.m is given twice (first on line 3)"},
    {"regressions/scene/name_parent.yaml", ":2:7: name must be a plain folder name under out/"},
    {"regressions/scene/name_absolute.yaml", "got '/tmp/absolute'"},
    {"regressions/scene/name_backslash.yaml", "name must be a plain folder name under out/ (no /, \\ or NUL"},
    {"regressions/scene/mesh_size_tiny.yaml", ":6:16: bodies[0].mesh_size must be at least 1e-09 m, got 1e-12"},
    {"regressions/tetgen/extra_index.tet", "fuzz.ele:2: an extra value '6' after tetrahedron 0 (index, 4 point indices"},
    {"regressions/tetgen/short_line.tet", "fuzz.ele:3: tetrahedron 1 (index, 4 point indices, 0 region attributes) is "
                                          "not complete on its line (it goes on to line 4)"},
    {"regressions/tetgen/node_extra_value.tet", "fuzz.node:4: an extra value '5' after point 1"},
    {"regressions/scene/obstacles_too_many.yaml", ":9:3: obstacles lists 101 obstacles, more than limits.max_obstacles = 100"},
    {"regressions/scene/obstacles_over_limit.yaml", "obstacles lists 3 obstacles, more than limits.max_obstacles = 2"},
    {"regressions/scene/poisson_huge.yaml", "materials.m.poisson_ratio must lie in (-1, 0.5), got 1.7e+308"},
    {"regressions/scene/bowl_huge.yaml", "thickness must be less than the radius 1.6e+308"},
    {"regressions/world/start_in_turned_box.yaml", "m deep in the obstacle 'turned' (obstacles[0]"},
    {"regressions/tetgen/huge_index.tet", "expected a tetrahedron index (a whole number from 0 to"},
    // hostile seeds: already handled, kept so they stay handled
    {"seeds/scene/yaml_billion_laughs.yaml", "unknown key lol0"},
    {"seeds/scene/yaml_laughs_as_gravity.yaml", "gravity[0] must be a finite number, got a list"},
    {"seeds/scene/laughs_as_bodies.yaml", "unknown key b;"},
    {"seeds/scene/duration_1e400.yaml", "duration must be a finite number, got '1e400'"},
    {"seeds/scene/duration_nan.yaml", "duration must be a finite number, got '.nan'"},
    {"seeds/scene/density_minus_inf.yaml", "materials.m.density must be a finite number, got '-.inf'"},
    {"seeds/scene/size_nan.yaml", "bodies[0].shape.size[0] must be a finite number, got '.NaN'"},
    {"seeds/scene/limits_huge.yaml", "limits.max_elements must be a whole number from 0 to 2000000000, got '1e300'"},
    {"seeds/scene/spp_huge.yaml", "render.resolution must be two whole numbers of pixels from 16 to 8192"},
    {"seeds/scene/merge_key.yaml", "missing required key materials.m.lambda"},
    {"seeds/scene/sequence_keys.yaml", "missing required key materials."},
    {"seeds/scene/tet_body.yaml", "sliver.node: element 1 is too large to compute with"},
    {"seeds/scene/deep_flow.yaml", "YAML syntax error"},
    {"seeds/scene/tabs_and_nul.yaml", "YAML syntax error"},
    {"seeds/scene/scalar_root.yaml", "the scene must be a mapping of keys to values, got 'just a string'"},
    {"seeds/scene/empty.yaml", "the scene must be a mapping of keys to values, got nothing"},
    {"seeds/scene/garbage.bin", "YAML syntax error"},
    {"seeds/scene/truncated.yaml", "YAML syntax error"},
    {"seeds/scene/truncated_body.yaml", "bodies[0] must be a mapping of keys to values, got nothing"},
    {"seeds/msh/version2.msh", "only gmsh format 4 is read, got version 2.2"},
    {"seeds/msh/binary_flag.msh", "only ASCII .msh files are read"},
    {"seeds/msh/nan_coordinate.msh", "fuzz.msh:26: expected a node coordinate (a finite number), got 'nan'"},
    {"seeds/msh/overflow_1e400.msh", "fuzz.msh:26: expected a node coordinate (a finite number), got '1e400'"},
    {"seeds/msh/huge_counts.msh", "fuzz.msh:9: expected the number of nodes (a whole number from 0 to 18), got '999999999999'"},
    {"seeds/msh/huge_block_count.msh", "expected the number of node blocks (a whole number from 0 to 19)"},
    {"seeds/msh/truncated.msh", "fuzz.msh: no tetrahedra (element type 4) in the file"},
    {"seeds/msh/unknown_node_tag.msh", "element 5 refers to node tag 80, which the $Nodes section does not define"},
    {"seeds/msh/unterminated_section.msh", "fuzz.msh:6: unexpected end of file"},
    {"seeds/msh/garbage.bin", "fuzz.msh:1: expected a section such as $MeshFormat"},
    {"seeds/msh/count_1e400.msh", "fuzz.msh:9: expected the number of node blocks (a finite number), got '1e400'"},
    {"seeds/tetgen/truncated.tet", "expected the number of tetrahedra (a whole number from 0 to 3), got '5'"},
    {"seeds/tetgen/no_ele.tet", "fuzz.ele:1: unexpected end of file"},
    {"seeds/tetgen/huge_count.tet", "expected the number of points (a whole number from 0 to 9), got '99999999999999'"},
    {"seeds/tetgen/huge_attributes.tet", "expected the number of attributes (a whole number from 0 to 1000)"},
    {"seeds/tetgen/overflow_1e400.tet", "fuzz.node:10: expected a point coordinate (a finite number), got '1e400'"},
    {"seeds/tetgen/nan.tet", "fuzz.node:10: expected a point coordinate (a finite number), got 'nan'"},
    {"seeds/tetgen/ten_node.tet", "fuzz.ele:2: tetrahedron 0 (index, 10 point indices, 0 region attributes) is not complete"},
    {"seeds/tetgen/out_of_range.tet", "fuzz.ele:2: tetrahedron 0 refers to point -900000000000, outside the 8 points"},
    {"seeds/tetgen/garbage.bin", "fuzz.node:1: expected the number of points (a finite number)"},
    // command lines (one argument per line): option values; --threads -3 printed a 309-digit bound before
    {"seeds/cli/run_negative_frames.txt", "scene: File does not exist: /nonexistent/scene.yaml"},
    {"seeds/cli/diff_fail_nan.txt", "--fail: must be a number >= 0, got 'nan'"},
    {"seeds/cli/render_huge_resolution.txt", "--resolution: must be WIDTHxHEIGHT, 16 to 8192 each, got 99999x1"},
    {"seeds/cli/threads_negative.txt", "--threads: Value -3 not in range 0 to 2000000000"},
    {"seeds/cli/sweep_zero_jobs.txt", "sweep: File does not exist: x.yaml"},
    {"seeds/cli/render_spp_overflow.txt", "--spp: Value 1e400 not in range 1 to 1024"},
    {"seeds/cli/sheet_frames_word.txt", "Could not convert: --frames = 1,-2,x"},
    {"seeds/cli/misspelt.txt", "unknown command 'rnu' (did you mean 'run'?)"},
    {"seeds/world/start_in_obstacle.yaml", ":6:5: body 'sliver' starts 0.0299688 m deep in the obstacle 'inside' (obstacles[0]"},
    {"seeds/tetgen/count_nan.tet", "fuzz.node:2: expected the number of points (a finite number), got 'nan'"},
};

using fracture::test::slurp;

using Loader = std::function<void(std::string_view)>;
const std::map<std::string, Loader> kLoaders = {
    {"scene", fracture::fuzz::loadSceneText},
    {"msh", fracture::fuzz::loadMshText},
    {"tetgen", fracture::fuzz::loadTetGenText},
    {"world", fracture::fuzz::buildAndStepSceneText},
    {"cli", fracture::fuzz::parseCommandLineText},
};

// The input error's message, or "" if the input loaded; any other outcome fails.
std::string loadMessage(const std::string& target, const fs::path& file) {
  try {
    kLoaders.at(target)(slurp(file));
  } catch (const fracture::Error& e) {
    EXPECT_EQ(e.kind(), fracture::ErrorKind::Input) << file << ": " << e.what();
    EXPECT_STRNE(e.what(), "") << file;
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": an exception other than fracture::Error: " << e.what();
    return "(std::exception)";
  }
  return "";
}

std::vector<std::pair<std::string, fs::path>> inputs(const std::string& folder) {
  std::vector<std::pair<std::string, fs::path>> out;
  for (const auto& [target, loader] : kLoaders) {
    const fs::path dir = kFuzzDir / folder / target;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back({target, e.path()});
  }
  return out;
}

std::string key(const fs::path& file) {
  return fs::relative(file, kFuzzDir).generic_string();
}

}  // namespace

TEST(FuzzRegression, EveryKeptInputEndsInTheInputErrorWithItsMessage) {
  const auto kept = inputs("regressions");
  EXPECT_GE(kept.size(), 4u);
  for (const auto& [target, file] : kept) {
    const auto it = kExpected.find(key(file));
    ASSERT_NE(it, kExpected.end()) << key(file) << " has no expected message in kExpected";
    const std::string message = loadMessage(target, file);
    EXPECT_NE(message.find(it->second), std::string::npos)
        << key(file) << ": expected '" << it->second << "' in: " << message;
  }
}

TEST(FuzzRegression, EverySeedLoadsOrEndsInItsExpectedMessage) {
  const auto seeds = inputs("seeds");
  EXPECT_GE(seeds.size(), 30u);
  std::set<std::string> seen;
  for (const auto& [target, file] : seeds) {
    const std::string message = loadMessage(target, file);
    const auto it = kExpected.find(key(file));
    if (it == kExpected.end()) {
      EXPECT_EQ(message, "") << key(file) << " is expected to load";
    } else {
      EXPECT_NE(message.find(it->second), std::string::npos)
          << key(file) << ": expected '" << it->second << "' in: " << message;
    }
    seen.insert(key(file));
  }
  for (const auto& [k, expected] : kExpected)
    if (k.rfind("seeds/", 0) == 0) {
      EXPECT_TRUE(seen.count(k)) << k << " is listed but missing";
    }
}

TEST(FuzzRegression, HostileScenesExitTwoFromTheCli) {
  // The scene files go beside a link to scenes/stability, so their relative mesh
  // paths resolve as they do for the fuzz target (which parses them as scenes/...).
  const fs::path dir = fs::temp_directory_path() / ("fracture_fuzz_regression_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::create_directory_symlink(fs::path(FRACTURE_SOURCE_DIR) / "scenes" / "stability", dir / "stability");
  int checked = 0;
  for (const char* folder : {"regressions", "seeds"})
    for (const auto& [target, file] : inputs(folder)) {
      const auto it = kExpected.find(key(file));
      if ((target != "scene" && target != "world") || it == kExpected.end()) continue;
      const fs::path copy = dir / file.filename();
      fs::copy_file(file, copy, fs::copy_options::overwrite_existing);
      const auto r = fracture::test::runFracture("check " + copy.string());
      EXPECT_EQ(r.exitCode, 2) << key(file) << ": " << r.output;
      EXPECT_NE(r.output.find("fracture: "), std::string::npos) << key(file) << ": " << r.output;
      EXPECT_NE(r.output.find(it->second), std::string::npos) << key(file) << ": expected '" << it->second
                                                              << "' in: " << r.output;
      ++checked;
    }
  EXPECT_GE(checked, 3);
  fs::remove_all(dir);
}

// The mesh readers' hostile inputs through the CLI too: each becomes the mesh of a
// one-body scene (a TetGen input split back into its .node and .ele files), and
// `fracture check` must exit 2 with the message the reader gives, naming the real file.
TEST(FuzzRegression, HostileMeshesExitTwoFromTheCli) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_fuzz_meshes_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto replace = [](std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
    return s;
  };
  int checked = 0;
  for (const char* folder : {"regressions", "seeds"})
    for (const auto& [target, file] : inputs(folder)) {
      const auto it = kExpected.find(key(file));
      if ((target != "msh" && target != "tetgen") || it == kExpected.end()) continue;
      const std::string stem = std::string(folder) + "_" + file.stem().string();
      std::string expected = it->second, mesh;
      // Through the CLI a .msh of format 2 or binary goes to gmsh's own reader
      // (app/mesh_io/gmsh_msh_file.hpp), which refuses these two in its words.
      if (key(file) == "seeds/msh/version2.msh") expected = "seeds_version2.msh: gmsh cannot read it";
      if (key(file) == "seeds/msh/binary_flag.msh") expected = "seeds_binary_flag.msh: gmsh read no tetrahedra from it";
      const std::string text = slurp(file);
      if (target == "msh") {
        mesh = (dir / (stem + ".msh")).string();
        std::ofstream(mesh, std::ios::binary) << text;
        expected = replace(expected, "fuzz.msh", mesh);
      } else {
        const std::size_t at = text.find(fracture::fuzz::kEleMarker);
        mesh = (dir / (stem + ".node")).string();
        const std::string ele = (dir / (stem + ".ele")).string();
        std::ofstream(mesh, std::ios::binary) << text.substr(0, at);
        std::ofstream(ele, std::ios::binary)
            << (at == std::string::npos ? std::string() : text.substr(at + fracture::fuzz::kEleMarker.size()));
        expected = replace(replace(expected, "fuzz.node", mesh), "fuzz.ele", ele);
      }
      const fs::path scene = dir / (stem + ".yaml");
      std::ofstream(scene) << "materials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}\n"
                           << "bodies:\n  - shape: {type: mesh, path: " << fs::path(mesh).filename().string()
                           << "}\n    material: m\n";
      const auto r = fracture::test::runFracture("check " + scene.string());
      EXPECT_EQ(r.exitCode, 2) << key(file) << ": " << r.output;
      EXPECT_NE(r.output.find("fracture: "), std::string::npos) << key(file) << ": " << r.output;
      EXPECT_NE(r.output.find(expected), std::string::npos) << key(file) << ": expected '" << expected
                                                            << "' in: " << r.output;
      ++checked;
    }
  EXPECT_GE(checked, 20);
  fs::remove_all(dir);
}
