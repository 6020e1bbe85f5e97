// Sweep files (app/sweep/sweep_spec.hpp): a list or grid over dotted scene keys expands
// into the variant scenes it says, in order, with each value in its place; every
// mistake is an input error naming the sweep file, its line and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/scene/scene.hpp"
#include "app/sweep/slurm_runner.hpp"
#include "app/sweep/sweep_spec.hpp"
#include "sim/error.hpp"
#include "support/run_fracture.hpp"

namespace fs = std::filesystem;
using fracture::Error;
using fracture::ErrorKind;
using namespace fracture::app;

namespace {

const std::string kBase = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";

class SweepSpecTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fracture_sweep_spec_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const std::string path = (dir_ / "sweep.yaml").string();
    std::ofstream(path) << "base: " << kBase << "\noutput: " << (dir_ / "out").string() << "\n" << text;
    return path;
  }
  // The message of the input error loading `text` throws (empty: none thrown).
  std::string errorOf(const std::string& text) {
    try {
      loadSweep(write(text));
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

}  // namespace

TEST_F(SweepSpecTest, AListGivesOneVariantPerValueWithTheValueInItsScene) {
  const SweepSpec s = loadSweep(write("name: tough\nlist:\n  materials.clay.toughness: [52.9, 39.6, 33.1, 13.2]\n"));
  ASSERT_EQ(s.variants.size(), 4u);
  const double expected[] = {52.9, 39.6, 33.1, 13.2};
  for (std::size_t i = 0; i < 4; ++i) {
    const SweepVariant& v = s.variants[i];
    EXPECT_EQ(v.name, "tough_" + std::to_string(i));
    const Scene scene = parseScene(v.sceneText, s.scenePath(v));
    EXPECT_EQ(scene.materials.at("clay").toughness, expected[i]);  // the same decimal text, the same double
    EXPECT_EQ(scene.name, v.name);
    EXPECT_EQ(scene.output, s.runFolder(v));
    EXPECT_EQ(scene.bodies.at(0).meshSize, 0.015);  // the rest is the base's
  }
  EXPECT_EQ(s.variants[1].values.at(0).first, "materials.clay.toughness");
  EXPECT_EQ(s.variants[1].values.at(0).second, "39.6");
}

TEST_F(SweepSpecTest, AGridCrossesItsKeysWithTheLastFastestAndIndexesLists) {
  const SweepSpec s = loadSweep(write("list:\n  materials.clay.toughness: [5, 6]\n"
                                      "grid:\n  bodies.0.velocity: [[6, 0, 0], [7, 0, 0]]\n"
                                      "  fracture.snap_angle: [0.1, 0.2, 0.3]\n"
                                      "names: [a, b, c, d, e, f, g, h, i, j, k, l]\n"));
  ASSERT_EQ(s.variants.size(), 12u);  // 2 list values x 2 x 3
  const Scene last = parseScene(s.variants[11].sceneText, "l.yaml");
  EXPECT_EQ(last.materials.at("clay").toughness, 6);
  EXPECT_EQ(last.bodies.at(0).velocity.x(), 7);
  EXPECT_EQ(last.fracture.remesh.snapAngle, 0.3);  // a key the base leaves out, set in its mapping
  const Scene second = parseScene(s.variants[1].sceneText, "b.yaml");
  EXPECT_EQ(second.materials.at("clay").toughness, 5);
  EXPECT_EQ(second.bodies.at(0).velocity.x(), 6);
  EXPECT_EQ(second.fracture.remesh.snapAngle, 0.2);
  EXPECT_EQ(s.variants[4].name, "e");
}

TEST_F(SweepSpecTest, TheSameSweepExpandsToTheSameBytes) {
  const std::string path = write("list:\n  materials.clay.toughness: [5, 6]\n");
  EXPECT_EQ(loadSweep(path).variants[1].sceneText, loadSweep(path).variants[1].sceneText);
}

TEST_F(SweepSpecTest, MistakesNameTheFileTheLineAndTheKey) {
  // The sweep's own lines start at line 3 (base and output come first).
  std::string e = errorOf("list:\n  materials.glass.toughness: [1, 2]\n");
  EXPECT_NE(e.find("sweep.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("list.materials.glass.toughness"), std::string::npos) << e;
  EXPECT_NE(e.find("no key 'materials.glass'"), std::string::npos) << e;

  e = errorOf("list:\n  materials.clay.toughness: []\n");
  EXPECT_NE(e.find("sweep.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("non-empty list"), std::string::npos) << e;

  e = errorOf("grid:\n  materials.clay.toughness: [1,2,3,4,5,6,7,8,9,10,11]\n"
              "  materials.clay.density: [1,2,3,4,5,6,7,8,9,10,11]\n  materials.clay.mu: [1,2,3,4,5,6,7,8,9,10,11]\n");
  EXPECT_NE(e.find("sweep.yaml:6:"), std::string::npos) << e;  // the key that passes the bound
  EXPECT_NE(e.find("more than 1000 variants"), std::string::npos) << e;

  e = errorOf("list:\n  materials.clay.toughness: [1, 2]\n  materials.clay.density: [1, 2, 3]\n");
  EXPECT_NE(e.find("sweep.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("as many"), std::string::npos) << e;

  e = errorOf("list:\n  materials.clay.toughness: [1, -2]\n");  // the loader's own check, at the sweep's line
  EXPECT_NE(e.find("sweep.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("variant sweep_1 (materials.clay.toughness: -2) is not a valid scene"), std::string::npos) << e;
  EXPECT_NE(e.find("toughness"), std::string::npos) << e;

  e = errorOf("list:\n  bodies.3.mesh_size: [0.01]\n");
  EXPECT_NE(e.find("index from 0 to 0"), std::string::npos) << e;
  e = errorOf("list:\n  name: [a, b]\n");
  EXPECT_NE(e.find("the sweep sets each variant's name"), std::string::npos) << e;
  e = errorOf("lists:\n  materials.clay.toughness: [1]\n");
  EXPECT_NE(e.find("lists"), std::string::npos) << e;
  e = errorOf("list:\n  materials.clay.toughness: [1, 2]\nnames: [a, a]\n");
  EXPECT_NE(e.find("'a' is given twice"), std::string::npos) << e;
  e = errorOf("");
  EXPECT_NE(e.find("needs list: or grid:"), std::string::npos) << e;
}

TEST_F(SweepSpecTest, TheCommandExitsTwoOnABadSweepFile) {
  const std::string path = write("list:\n  materials.clay.toughnes: [1, 2]\n");
  const auto r = fracture::test::runFracture({"sweep", path, "--no-render"});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("sweep.yaml:4:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << "nothing is written for a bad sweep";
}

TEST(SlurmRenderChunks, SplitEachVariantsFramesIntoRangesThatCoverThemOnce) {
  // 16 frames (0..15) in tasks of 10: two chunks per variant, the second short.
  EXPECT_EQ(renderChunksPerVariant(15, 10), 2);
  const RenderChunk a = renderChunk(1, 15, 10), b = renderChunk(2, 15, 10);
  EXPECT_EQ(a.variant, 0u);
  EXPECT_EQ(a.first, 10);
  EXPECT_EQ(a.last, 15);
  EXPECT_EQ(b.variant, 1u);
  EXPECT_EQ(b.first, 0);
  EXPECT_EQ(b.last, 9);
  EXPECT_EQ(renderChunksPerVariant(9, 10), 1);
}
