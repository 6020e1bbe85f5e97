// A run deletes only what runs wrote (app/run/output_folder.cpp): issue 22 items 8 and 13.
// Each case runs the real executable on a one-frame, unrendered scene.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_fracture.hpp"
#include "support/file_text.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

using fracture::test::runFracture;

const char* kScene = R"(duration: 0.01
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

fs::path scratch(const std::string& what) {
  const fs::path d = fracture::test::freshScratchFolder("output_folder_" + what);
  fs::create_directories(d / "out");
  std::ofstream(d / "scene.yaml") << kScene;
  return d;
}

fracture::test::CommandResult runOnce(const fs::path& d) {
  return runFracture({"run", (d / "scene.yaml").string(), "-o", (d / "out").string(), "--frames", "0", "--no-render",
                      "-q"});
}

using fracture::test::slurp;

}  // namespace

TEST(OutputFolder, ARunReplacesTheFramesOfTheRunBefore) {
  const fs::path d = scratch("rerun");
  ASSERT_EQ(runOnce(d).exitCode, 0);
  const auto r = runOnce(d);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::is_regular_file(d / "out" / "frame_00000.ply"));
  fs::remove_all(d);
}

// Before: std::filesystem::remove threw on the non-empty folder, exit 70 "internal error".
TEST(OutputFolder, AFolderNamedLikeAFrameIsRefusedWithExitTwoAndKept) {
  for (const bool empty : {false, true}) {
    const fs::path d = scratch(empty ? "emptydir" : "fulldir");
    ASSERT_EQ(runOnce(d).exitCode, 0);  // a run's folder: it has run.jsonl
    const fs::path folder = d / "out" / "frame_00001.png";
    fs::create_directory(folder);
    if (!empty) std::ofstream(folder / "keep.txt") << "mine";
    const auto r = runOnce(d);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("frame_00001.png: is not a file but is named like a run's output"), std::string::npos)
        << r.output;
    EXPECT_TRUE(fs::is_directory(folder)) << "empty " << empty << ": the folder was deleted";
    if (!empty) {
      EXPECT_EQ(slurp(folder / "keep.txt"), "mine");
    }
    fs::remove_all(d);
  }
}

// Before: a new run deleted every frame_NNNNN.png in its output folder, whoever wrote it.
TEST(OutputFolder, FramesNoRunWroteAreNotDeleted) {
  const fs::path d = scratch("foreign");
  std::ofstream(d / "out" / "frame_00003.png") << "a picture of mine";
  const auto r = runOnce(d);
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("holds frame_00003.png but no run.jsonl, so no fracture run wrote it"), std::string::npos)
      << r.output;
  EXPECT_EQ(slurp(d / "out" / "frame_00003.png"), "a picture of mine");
  fs::remove_all(d);
}

// Before: a folder named like a file a run removes (checkpoint.bin, obstacles.ply,
// frames.pvd) made std::filesystem::remove throw, exit 70 "internal error". Now exit 4
// naming the path and the reason, and the folder is kept.
TEST(OutputFolder, AFolderNamedLikeARunFileEndsInExitFourAndIsKept) {
  for (const char* name : {"checkpoint.bin", "checkpoint.prev.bin", "obstacles.ply", "frames.pvd"}) {
    const fs::path d = scratch("runfile");
    const fs::path folder = d / "out" / name;
    fs::create_directories(folder);
    std::ofstream(folder / "keep.txt") << "mine";
    const auto r = runOnce(d);
    EXPECT_EQ(r.exitCode, 4) << name << ": " << r.output;
    EXPECT_NE(r.output.find(std::string(name) + ": cannot remove the last run's file"), std::string::npos) << r.output;
    EXPECT_EQ(slurp(folder / "keep.txt"), "mine") << name;
    fs::remove_all(d);
  }
}

// A folder named like an atomic writer's temporary (NAME.tmp<pid>) is not one: kept,
// and the run goes on (before: exit 70 trying to remove it).
TEST(OutputFolder, AFolderNamedLikeATemporaryIsNotRemoved) {
  const fs::path d = scratch("tmpdir");
  const fs::path folder = d / "out" / "notes.tmp123";
  fs::create_directories(folder);
  std::ofstream(folder / "keep.txt") << "mine";
  std::ofstream(d / "out" / "run.jsonl.tmp456") << "a killed run's temporary";
  const auto r = runOnce(d);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(slurp(folder / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(d / "out" / "run.jsonl.tmp456"));
  fs::remove_all(d);
}
