// app/subprocess: external programs run from an argument list, never a shell, so a
// path with spaces, quotes, `%` or non-ASCII text is one argument and cannot inject.
#include "app/run/subprocess.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_fracture.hpp"

namespace fs = std::filesystem;
using fracture::app::findProgram;
using fracture::app::runProgram;

TEST(Subprocess, ArgumentsReachTheProgramUnchanged) {
  // printf's format is its first argument; the hostile text is the second, printed as is.
  const std::string hostile = "a b'c\"d%s $(touch injected) `id` ; | & \xC3\xA9";
  const auto r = runProgram({"printf", "%s", hostile}, true);
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output, hostile);
  EXPECT_FALSE(fs::exists("injected"));
}

TEST(Subprocess, ExitCodesAndMissingProgramsAreReported) {
  EXPECT_EQ(runProgram({"sh", "-c", "exit 3"}).exitCode, 3);
  EXPECT_EQ(runProgram({"no-such-program-fracture-test"}).exitCode, -1);
  EXPECT_EQ(runProgram({}).exitCode, -1);
  EXPECT_TRUE(findProgram("sh").has_value());
  EXPECT_FALSE(findProgram("no-such-program-fracture-test").has_value());
  EXPECT_FALSE(findProgram("").has_value());
}

TEST(Subprocess, VideoIsWrittenIntoAFolderWithQuotesPercentAndNonAscii) {
  if (!findProgram("ffmpeg")) GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg): --video not tested";
  const fs::path dir = fs::temp_directory_path() / ("fracture_video_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path scene = dir / "drop.yaml";
  std::ofstream(scene) << R"(name: video
duration: 0.04
frame_rate: 100
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
    position: [0, 0, 0.06]
obstacles:
  - type: plane
)";
  const fs::path out = dir / "a b'c%d \xC3\xA9";
  const auto r = fracture::test::runFracture(std::vector<std::string>{
      "run", scene.string(), "-o", out.string(), "--video", "--video-fps", "25", "--resolution", "32x24", "--spp", "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (int f = 0; f <= 4; ++f) EXPECT_TRUE(fs::exists(out / ("frame_0000" + std::to_string(f) + ".png"))) << f;
  ASSERT_TRUE(fs::exists(out / "video.mp4")) << r.output;
  EXPECT_GT(fs::file_size(out / "video.mp4"), 100u);
  // 100 simulated frames per second played at 25: the slow-motion factor is printed.
  EXPECT_NE(r.output.find("slow motion: 4x"), std::string::npos) << r.output;
  fs::remove_all(dir);
}
