// `fracture render` end to end: a finished run drawn again from what it saved, byte
// for byte with nothing overridden; a new camera and size on every frame; frame ranges;
// and the errors (exit 2, naming what is missing).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/run/render_command.hpp"
#include "render/png_io.hpp"
#include "support/run_fracture.hpp"
#include "support/file_text.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

using fracture::test::slurp;

// A block dropped on the floor beside a falling sphere (an obstacle that moves, so its
// pose changes per frame), with a body colour by name: 4 frames at 64x48.
const char* kScene = R"(name: render_drop
duration: 0.03
frame_rate: 100
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - name: block
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
    position: [0, 0, 0.052]
    velocity: [0, 0, -1]
obstacles:
  - type: plane
  - type: sphere
    name: ball
    radius: 0.04
    motion: dynamic
    density: 1000
    position: [0.15, 0, 0.2]
    velocity: [0, 0, -2]
render:
  resolution: [64, 48]
  spp: 2
  bodies:
    block: {color: [0.2, 0.5, 0.8]}
)";

struct RenderTest : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("fracture_render_" + std::to_string(::getpid()));
  fs::path run = dir / "run";
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "drop.yaml") << kScene;
    ASSERT_EQ(0, fracture::test::runFracture({"run", "-q", (dir / "drop.yaml").string(), "-o", run.string()}).exitCode);
  }
  void TearDown() override { fs::remove_all(dir); }
  static std::string frame(int k) {
    char b[32];
    std::snprintf(b, sizeof b, "frame_%05d.png", k);
    return b;
  }
  static std::vector<std::string> pngs(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".png") names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

fracture::test::CommandResult render(std::vector<std::string> args) {
  args.insert(args.begin(), "render");
  return fracture::test::runFracture(args);
}

}  // namespace

TEST_F(RenderTest, WithNothingOverriddenEveryFrameIsTheRunsByteForByte) {
  ASSERT_EQ(pngs(run).size(), 4u);  // 0.03 s at 100 frames/s: frames 0 to 3
  const auto r = render({run.string(), "-o", (dir / "again").string()});
  ASSERT_EQ(0, r.exitCode) << r.output;
  EXPECT_EQ(pngs(dir / "again"), pngs(run));
  for (int k = 0; k <= 3; ++k) EXPECT_TRUE(slurp(run / frame(k)) == slurp(dir / "again" / frame(k))) << frame(k);
  // The default output is the run's own folder: the same bytes again.
  const std::string before = slurp(run / frame(2));
  ASSERT_EQ(0, render({run.string(), "-q"}).exitCode);
  EXPECT_TRUE(before == slurp(run / frame(2)));
}

TEST_F(RenderTest, ANewCameraAndSizeWritesEveryFrameAtThatSizeAndDifferent) {
  const auto r = render({run.string(), "--camera", "0.5,-0.4,0.3,0,0,0.05,40", "--resolution", "80x40"});
  ASSERT_EQ(0, r.exitCode) << r.output;
  EXPECT_NE(r.output.find("wrote " + (run / "render" / frame(3)).string() + " (4/4"), std::string::npos) << r.output;
  ASSERT_EQ(pngs(run / "render"), pngs(run));  // every frame, beside (not over) the run's
  for (int k = 0; k <= 3; ++k) {
    const auto png = fracture::render::readPng((run / "render" / frame(k)).string());
    EXPECT_EQ(png.image.width, 80);
    EXPECT_EQ(png.image.height, 40);
    EXPECT_FALSE(slurp(run / frame(k)) == slurp(run / "render" / frame(k)));
  }
  // The same camera at the run's size differs from the run's frames too (the view moved).
  ASSERT_EQ(0, render({run.string(), "-q", "--camera", "0.5,-0.4,0.3,0,0,0.05", "-o", (dir / "cam").string()}).exitCode);
  EXPECT_EQ(fracture::render::readPng((dir / "cam" / frame(1)).string()).image.width, 64);
  EXPECT_FALSE(slurp(run / frame(1)) == slurp(dir / "cam" / frame(1)));
}

TEST_F(RenderTest, AFrameRangeWritesExactlyThoseFrames) {
  ASSERT_EQ(0, render({run.string(), "-q", "--frames", "1:2", "-o", (dir / "part").string()}).exitCode);
  EXPECT_EQ(pngs(dir / "part"), (std::vector<std::string>{frame(1), frame(2)}));
  EXPECT_TRUE(slurp(run / frame(2)) == slurp(dir / "part" / frame(2)));
  // A second task of the same split into the same folder, and a single frame.
  ASSERT_EQ(0, render({run.string(), "-q", "--frames", "3:", "-o", (dir / "part").string()}).exitCode);
  ASSERT_EQ(0, render({run.string(), "-q", "--frames", "0", "-o", (dir / "part").string()}).exitCode);
  EXPECT_EQ(pngs(dir / "part"), pngs(run));
}

TEST_F(RenderTest, AStillRunningRunRendersTheFramesItHasWritten) {
  // The log as a run going has it after frame 1: its header and two frame lines.
  std::istringstream log(slurp(run / "run.jsonl"));
  std::string header, f0, f1;
  std::getline(log, header), std::getline(log, f0), std::getline(log, f1);
  std::ofstream(run / "run.jsonl") << header << "\n" << f0 << "\n" << f1 << "\n";
  ASSERT_EQ(0, render({run.string(), "-q", "-o", (dir / "so_far").string()}).exitCode);
  EXPECT_EQ(pngs(dir / "so_far"), (std::vector<std::string>{frame(0), frame(1)}));
  const auto r = render({run.string(), "--frames", "1:3", "-o", (dir / "so_far").string()});
  EXPECT_EQ(2, r.exitCode);
  EXPECT_NE(r.output.find("frames 0 to 1 so far"), std::string::npos) << r.output;
}

TEST_F(RenderTest, ErrorsExitTwoNamingWhatIsMissing) {
  auto expectError = [](const fracture::test::CommandResult& r, const std::string& text) {
    EXPECT_EQ(2, r.exitCode) << r.output;
    EXPECT_NE(r.output.find(text), std::string::npos) << r.output;
  };
  fs::create_directories(dir / "empty");
  expectError(render({(dir / "empty").string()}), (dir / "empty").string() + ": not a run's output folder (no run.jsonl)");
  expectError(render({(dir / "nowhere").string()}), "no such folder");
  expectError(render({run.string(), "--frames", "2:9"}), "but the run has frames 0 to 3 so far");
  expectError(render({run.string(), "--frames", "3:1"}), "must be A:B");
  expectError(render({run.string(), "--camera", "1,2,3"}), "--camera must be auto, whole_run or PX,PY,PZ");
  expectError(render({run.string(), "--camera", "0,0,1,0,0,0"}), "straight up or down");
  expectError(render({run.string(), "--resolution", "8x8"}), "--resolution");
  // An override into the run's own folder is refused unless asked.
  expectError(render({run.string(), "--spp", "1", "-o", run.string()}), "--replace-frames");
  // A folder holding frames no render wrote is not written over.
  fs::create_directories(dir / "foreign");
  std::ofstream(dir / "foreign" / frame(0)) << "mine";
  expectError(render({run.string(), "-o", (dir / "foreign").string()}), "but no rendered_from.txt");
  EXPECT_EQ(slurp(dir / "foreign" / frame(0)), "mine");
  // A frame without its surfaces, and a run saved before the manifest existed.
  fs::remove(run / "frame_00002.ply");
  expectError(render({run.string(), "-o", (dir / "x").string()}), "frame_00002.ply: missing");
  fs::remove(run / "render.yaml");
  expectError(render({run.string(), "-o", (dir / "x").string()}), run.string() + ": no render.yaml");
}

// A block thrown sideways through the air leaves frame 0's view; --camera whole_run
// frames every frame at once, so it stays whole in the picture to the last frame.
TEST(RenderWholeRun, KeepsAPieceInViewThatLeavesFrameZerosFraming) {
  const fs::path d = fracture::test::freshScratchFolder("render_whole_run");
  std::ofstream(d / "fly.yaml") << R"(name: fly
duration: 0.1
frame_rate: 100
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - name: block
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
    position: [0, 0, 0.3]
    velocity: [4, 0, 0]
render:
  resolution: [64, 48]
  spp: 2
  bodies:
    block: {color: [0.2, 0.5, 0.8]}
)";
  ASSERT_EQ(0, fracture::test::runFracture({"run", "-q", (d / "fly.yaml").string(), "-o", (d / "run").string()})
                   .exitCode);
  const auto whole = render({(d / "run").string(), "-q", "--camera", "whole_run", "-o", (d / "whole").string()});
  ASSERT_EQ(0, whole.exitCode) << whole.output;
  // The block's pixels: blue over red by more than 60 of 255 (the grey background and
  // its shading differ by under 20; the lit and shaded faces of the block by over 80).
  struct Count { int block = 0, onBorder = 0; };
  const auto count = [](const fs::path& png) {
    const auto image = fracture::render::readPng(png.string()).image;
    Count c;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x < image.width; ++x) {
        const uint8_t* p = image.pixel(x, y);
        if (int(p[2]) - int(p[0]) <= 60) continue;
        ++c.block;
        if (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1) ++c.onBorder;
      }
    return c;
  };
  for (int k = 0; k <= 10; ++k) {
    const Count c = count(d / "whole" / RenderTest::frame(k));
    EXPECT_GE(c.block, 20) << "frame " << k;  // a block of at least about 4x5 pixels
    EXPECT_EQ(c.onBorder, 0) << "frame " << k;  // and none of it cut by the edge
  }
  // The run's own camera (auto: framed on frame 0) has lost it by the last frame.
  EXPECT_GT(count(d / "run" / RenderTest::frame(0)).block, 200);
  EXPECT_LT(count(d / "run" / RenderTest::frame(10)).block, 20);
}

TEST(FrameRange, ParsesInclusiveRangesWithinTheRun) {
  int a = -1, b = -1;
  std::string e;
  EXPECT_TRUE(fracture::app::parseFrameRange("3:7", 9, a, b, e));
  EXPECT_EQ(a, 3);
  EXPECT_EQ(b, 7);
  EXPECT_TRUE(fracture::app::parseFrameRange("4:", 9, a, b, e));
  EXPECT_EQ(b, 9);
  EXPECT_TRUE(fracture::app::parseFrameRange("5", 9, a, b, e));
  EXPECT_EQ(a, 5);
  EXPECT_EQ(b, 5);
  for (const char* bad : {"", ":3", "3:2", "-1:2", "a:b", "1:2:3", "1-2"}) EXPECT_FALSE(fracture::app::parseFrameRange(bad, 9, a, b, e)) << bad;
  EXPECT_FALSE(fracture::app::parseFrameRange("8:10", 9, a, b, e));
}

TEST_F(RenderTest, SceneOverrideTakesThatScenesRenderSection) {
  // The run's own scene: its render section is the run's, so the frames are the run's.
  ASSERT_EQ(0, render({run.string(), "-q", "--scene", (dir / "drop.yaml").string(), "-o", (dir / "same").string()})
                   .exitCode);
  for (int k = 0; k <= 3; ++k) EXPECT_TRUE(slurp(run / frame(k)) == slurp(dir / "same" / frame(k))) << frame(k);
  // Another colour for the block by name: every frame differs.
  std::string scene = kScene;
  scene.replace(scene.find("[0.2, 0.5, 0.8]"), 15, "[0.9, 0.1, 0.1]");
  std::ofstream(dir / "red.yaml") << scene;
  ASSERT_EQ(0, render({run.string(), "-q", "--scene", (dir / "red.yaml").string()}).exitCode);
  for (int k = 0; k <= 3; ++k) EXPECT_FALSE(slurp(run / frame(k)) == slurp(run / "render" / frame(k))) << frame(k);
  // A scene whose render section names a body the run does not have is refused.
  scene.replace(scene.find("    block: {color"), 10, "    other:");
  scene.replace(scene.find("  - name: block"), 15, "  - name: other");
  std::ofstream(dir / "other.yaml") << scene;
  const auto r = render({run.string(), "--scene", (dir / "other.yaml").string(), "-o", (dir / "o").string()});
  EXPECT_EQ(2, r.exitCode);
  EXPECT_NE(r.output.find("render.bodies.other names no body of the run"), std::string::npos) << r.output;
}

// The regression tear: crack faces (their own colour) and a camera fixed in the scene.
TEST(RenderOfATear, CrackFacesAndASceneCameraComeOutByteForByte) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_render_tear_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string scene = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";
  ASSERT_EQ(0, fracture::test::runFracture({"run", "-q", scene, "-o", (dir / "run").string()}).exitCode);
  // The last frame has crack surface (faces flagged 1), so the Fracture look is drawn.
  const std::string ply = slurp(dir / "run" / "frame_00006.ply");
  ASSERT_NE(ply.find(" 0 1 0\n"), std::string::npos) << "no crack face: the test would not cover them";
  const auto r = render({(dir / "run").string(), "-q", "-o", (dir / "again").string()});
  ASSERT_EQ(0, r.exitCode) << r.output;
  for (int k = 0; k <= 6; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    EXPECT_TRUE(slurp(dir / "run" / name) == slurp(dir / "again" / name)) << name;
  }
  fs::remove_all(dir);
}
