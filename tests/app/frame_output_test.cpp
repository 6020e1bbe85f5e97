// Frame files (app/run/frame_output.hpp): the names a run writes and the ones a new or
// resumed run removes.
#include "app/run/frame_output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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
