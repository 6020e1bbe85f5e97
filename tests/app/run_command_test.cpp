// `fracture run` end to end: frames and log on disk, identical bytes for 1 and 2 threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_fracture.hpp"
#include "support/file_text.hpp"

namespace fs = std::filesystem;

namespace {

using fracture::test::slurp;

const char* kScene = R"(name: drop
duration: 0.02
frame_rate: 100
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.04
    material: m
    position: [0, 0, 0.052]
    velocity: [0, 0, -1]
obstacles:
  - type: plane
)";

int run(const std::string& args) { return fracture::test::runFracture(args).exitCode; }

}  // namespace

TEST(RunCommand, WritesEveryFrameAndIsIdenticalForOneAndTwoThreads) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_run_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "drop.yaml") << kScene;
  // Rendered at a small size so the PNGs are compared too.
  const std::string opts = " run -q --resolution 64x48 --spp 2 " + (dir / "drop.yaml").string() + " -o ";
  ASSERT_EQ(0, run("--threads 1" + opts + (dir / "t1").string()));
  ASSERT_EQ(0, run("--threads 2" + opts + (dir / "t2").string()));
  // 0.02 s at 100 frames/s: frames 0, 1 and 2.
  for (int f = 0; f <= 2; ++f) {
    const std::string name = "frame_0000" + std::to_string(f) + ".ply";
    ASSERT_TRUE(fs::exists(dir / "t1" / name)) << name;
    const std::string a = slurp(dir / "t1" / name), b = slurp(dir / "t2" / name);
    EXPECT_EQ(a.substr(0, 3), "ply");
    EXPECT_TRUE(a == b) << name << " differs between 1 and 2 threads";
    const std::string png = "frame_0000" + std::to_string(f) + ".png";
    const std::string pa = slurp(dir / "t1" / png), pb = slurp(dir / "t2" / png);
    EXPECT_EQ(pa.substr(1, 3), "PNG") << png;
    EXPECT_TRUE(pa == pb) << png << " differs between 1 and 2 threads";
  }
  EXPECT_FALSE(fs::exists(dir / "t1" / "frame_00003.ply"));
  // The frames of the two runs compare equal with `fracture diff` (exit 0), a contact
  // sheet of them is written, and a two-view turntable of the scene.
  EXPECT_EQ(0, run("diff " + (dir / "t1").string() + " " + (dir / "t2").string()));
  EXPECT_EQ(0, run("contact-sheet " + (dir / "t1").string() + " -n 3"));
  EXPECT_TRUE(fs::exists(dir / "t1" / "contact_sheet.png"));
  EXPECT_EQ(0, run("turntable -q --views 2 --resolution 64x48 --spp 1 " + (dir / "drop.yaml").string() + " -o " +
                   (dir / "tt").string()));
  EXPECT_TRUE(fs::exists(dir / "tt" / "turntable_001.png"));
  EXPECT_TRUE(fs::exists(dir / "tt" / "turntable_sheet.png"));
  // --no-render writes no PNG and starts no renderer (no "render" stage in the log).
  ASSERT_EQ(0, run("run -q --no-render " + (dir / "drop.yaml").string() + " -o " + (dir / "nr").string()));
  EXPECT_FALSE(fs::exists(dir / "nr" / "frame_00000.png"));
  EXPECT_EQ(slurp(dir / "nr" / "run.jsonl").find("\"render\""), std::string::npos);
  // Pay for use: one unbreakable body over a plane runs no fracture stage and no
  // body-body broad phase; the ground's own stage is there.
  const std::string stages = slurp(dir / "nr" / "run.jsonl");
  EXPECT_EQ(stages.find("\"fracture\""), std::string::npos);
  EXPECT_EQ(stages.find("\"contact:tet_contact\""), std::string::npos);
  EXPECT_NE(stages.find("\"contact:ground\""), std::string::npos);
  // The log has a header line plus one line per frame, each a JSON object.
  std::istringstream log(slurp(dir / "t1" / "run.jsonl"));
  int lines = 0;
  for (std::string line; std::getline(log, line); ++lines) EXPECT_EQ(line.front(), '{');
  EXPECT_EQ(lines, 4);
}
