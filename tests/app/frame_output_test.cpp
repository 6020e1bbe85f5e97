// Frame files (app/run/frame_output.hpp): the names a run writes and the ones a new or
// resumed run removes.
#include "app/run/frame_output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <regex>
#include <set>

#include "support/run_fracture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fracture;

TEST(FrameOutput, FrameNumberReadsOnlyFrameFilesOfTheGivenExtensions) {
  EXPECT_EQ(app::frameNumber("frame_00012.png", {"ply", "png"}), 12);
  EXPECT_EQ(app::frameNumber("frame_00012.ply", {"ply"}), 12);
  EXPECT_EQ(app::frameNumber("frame_00012.png", {"ply"}), -1);
  EXPECT_EQ(app::frameNumber("frame_0012.png", {"png"}), -1);   // four digits: not ours
  EXPECT_EQ(app::frameNumber("frame_0001x.png", {"png"}), -1);
  EXPECT_EQ(app::frameNumber("frame_00012.pngx", {"png"}), -1);
  EXPECT_EQ(app::frameNumber("run.jsonl", {"png"}), -1);
  EXPECT_EQ(fs::path(app::framePath("out/x", 7, "ply")), fs::path("out/x") / "frame_00007.ply");
}

TEST(FrameOutput, RemoveFramesAfterKeepsEarlierFramesAndOtherFiles) {
  const fs::path dir = fs::path(::testing::TempDir()) / "frame_output_remove";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name : {"frame_00000.png", "frame_00001.ply", "frame_00002.png", "frame_00003.ply", "video.mp4",
                           "run.jsonl", "checkpoint.bin", "frame_00004.txt"})
    std::ofstream(dir / name) << "x";
  app::removeFramesAfter(dir.string(), 1);
  for (const char* kept : {"frame_00000.png", "frame_00001.ply", "run.jsonl", "checkpoint.bin", "frame_00004.txt"})
    EXPECT_TRUE(fs::exists(dir / kept)) << kept;
  for (const char* gone : {"frame_00002.png", "frame_00003.ply", "video.mp4"}) EXPECT_FALSE(fs::exists(dir / gone)) << gone;
  app::removeFramesAfter(dir.string(), -1);  // a new run: every frame goes
  EXPECT_FALSE(fs::exists(dir / "frame_00000.png"));
  EXPECT_FALSE(fs::exists(dir / "frame_00001.ply"));
  EXPECT_TRUE(fs::exists(dir / "run.jsonl"));
  fs::remove_all(dir);
}

}  // namespace

// Which files a run writes: the scene's `outputs`, the command line's --outputs over it,
// and a resumed run the same as the run it continues. Bad names exit 2, naming the place.
namespace {

const char* kSmallBox = R"(name: box
duration: 0.002
frame_rate: 1000
outputs: [vtu]
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

std::set<std::string> namesIn(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != ".lock") out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST(OutputFormats, SceneListCommandLineAndResumeChooseTheFiles) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_formats_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "box.yaml") << kSmallBox;
  const std::string scene = (dir / "box.yaml").string();
  auto r = test::runFracture({"run", "-q", "--frames", "1", "--checkpoint-every", "1", scene, "-o", (dir / "a").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(namesIn(dir / "a"), (std::set<std::string>{"frame_00000.vtu", "frame_00001.vtu", "frames.pvd", "run.jsonl",
                                                       "checkpoint.bin", "render.yaml"}));
  // Resumed: still only VTU, and the series lists all three frames.
  r = test::runFracture({"run", "-q", "--frames", "2", "--resume", (dir / "a").string(), scene});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "a" / "frame_00002.vtu"));
  EXPECT_FALSE(fs::exists(dir / "a" / "frame_00002.ply"));
  std::ifstream pvd(dir / "a" / "frames.pvd");
  const std::string series((std::istreambuf_iterator<char>(pvd)), std::istreambuf_iterator<char>());
  EXPECT_NE(series.find("file=\"frame_00002.vtu\""), std::string::npos) << series;
  // The command line over the scene; a new run in the folder removes the old series.
  r = test::runFracture({"run", "-q", "--frames", "1", "--outputs", "obj,ply", scene, "-o", (dir / "a").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(namesIn(dir / "a"), (std::set<std::string>{"frame_00000.obj", "frame_00001.obj", "frame_00000.ply",
                                                       "frame_00001.ply", "frames.mtl", "run.jsonl",
                                                       "render.yaml"}));
  // Bad names: the scene's with file, line and key; the command line's with the option.
  std::ofstream(dir / "bad.yaml") << std::string(kSmallBox).replace(std::string(kSmallBox).find("[vtu]"), 5, "[png, gif]");
  r = test::runFracture({"run", "-q", (dir / "bad.yaml").string(), "-o", (dir / "b").string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("bad.yaml:4:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outputs 'gif' is not an output format; expected png, ply, vtu, obj"), std::string::npos)
      << r.output;
  for (const char* list : {"png,,ply", "vtk", "png,png"}) {
    r = test::runFracture({"run", "-q", "--outputs", list, scene, "-o", (dir / "c").string()});
    EXPECT_EQ(r.exitCode, 2) << list;
    EXPECT_NE(r.output.find("--outputs:"), std::string::npos) << list << ": " << r.output;
  }
  fs::remove_all(dir);
}

// run.jsonl holds each rigid obstacle's pose at every frame: a `linear` sphere moving
// at 1 m/s and turning at 10 rad/s about z is at x0 + t, turned by 10 t.
TEST(OutputFormats, RunLogHoldsTheObstaclePoses) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_poses_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string scene = kSmallBox;
  scene += R"(obstacles:
  - type: sphere
    name: ball
    radius: 0.05
    motion: linear
    position: [1, 0, 0.5]
    velocity: [1, 0, 0]
    angular_velocity: [0, 0, 10]
)";
  std::ofstream(dir / "poses.yaml") << scene;
  const auto r = test::runFracture({"run", "-q", "--frames", "2", "--outputs", "ply", (dir / "poses.yaml").string(),
                                    "-o", (dir / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::ifstream log(dir / "out" / "run.jsonl");
  int frames = 0;
  const std::regex pose(
      R"re("time":([^,]+),.*"obstacles":\[\{"name":"ball","position":\[([^,]+),([^,]+),([^\]]+)\],"orientation":\[([^,]+),([^,]+),([^,]+),([^\]]+)\]\}\])re");
  for (std::string line; std::getline(log, line);) {
    std::smatch m;
    if (line.find("\"frame\"") == std::string::npos) continue;
    ASSERT_TRUE(std::regex_search(line, m, pose)) << line;
    const double t = std::stod(m[1]);
    EXPECT_NEAR(std::stod(m[2]), 1 + t, 1e-12) << line;
    EXPECT_EQ(std::stod(m[3]), 0.0);
    EXPECT_NEAR(std::stod(m[4]), 0.5, 1e-12);
    EXPECT_NEAR(std::stod(m[5]), std::cos(5 * t), 1e-9) << line;  // (w, x, y, z), half the angle
    EXPECT_NEAR(std::stod(m[8]), std::sin(5 * t), 1e-9) << line;
    ++frames;
  }
  EXPECT_EQ(frames, 3);
  fs::remove_all(dir);
}
