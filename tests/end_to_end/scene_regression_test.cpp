// The CI regression scene (scenes/regression/tear_small.yaml, a small slab_pull): run end
// to end with rendering; its fragment count and final state hash must be the recorded
// ones, and its last frame must match tests/golden/tear_small_last.png. A change in any
// of them is a change of behaviour: look at it, then re-record with
//   FRACTURE_UPDATE_GOLDEN=1 ./build/tests/test_end_to_end --gtest_filter='SceneRegression*'
// (it prints the new count and hash to paste below, and rewrites the golden frame).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "render/image_diff.hpp"
#include "render/png_io.hpp"
#include "support/run_fracture.hpp"

namespace fs = std::filesystem;

namespace {

// Recorded from this build's own run (Release, x86-64-v3, -ffp-contract=off).
constexpr int kFragments = 29;
// Re-recorded 2026-12-23 when the fracture test's stress split moved from Eigen's closed-form
// eigen-solver to the blocked Jacobi one (sim/blocked_force_split.hpp): other rounding in f+,
// the same 28 fragments, and the last frame still within the golden's tolerance (kept).
// Re-recorded again 2026-12-23 for the restitution damper between pieces (contact.restitution,
// collide/restitution.hpp): the crumbs at the clamp touch and part more slowly; the same 28
// fragments, the last frame over the hard threshold at one crumb's edge (0.45 at one pixel,
// 0.82% of pixels over 0.02), so the golden frame was rewritten too.
// Re-recorded 2026-12-24 when the pair damper's point became the patches' centroid (it was
// the world's origin under the potential law without friction, collide/tet_contact.cpp):
// the crumbs at the clamp part differently; the same 28 fragments; the golden frame was
// rewritten (the crumbs' edges moved past the hard threshold).
// Re-recorded 2026-12-24 for the automatic step's node-by-node bound (sim/world.hpp): the
// elements' and the contacts' rows summed at each node, not their largest values, so a
// longer step; the same 28 fragments, the crumbs at the clamp elsewhere (the golden frame
// was rewritten: the slab torn off as before, looked at).
// Re-recorded 2026-12-25 for the in-reach step as the default (integrator.contact_bound)
// and the dampers' caps at the step being taken (sim::ExternalForce::beginStep): 1,148
// steps to the last frame and 29 fragments (with the new caps and contact rows
// everywhere: 1,299 steps and 28 fragments); the golden frame was rewritten (the slab
// torn off as before, a crumb more at the clamp).
constexpr const char* kStateHash = "c1aa22f6df8fcf83";

std::string field(const std::string& line, const std::string& key) {
  const std::string tag = "\"" + key + "\":";
  const std::size_t at = line.find(tag);
  if (at == std::string::npos) return "";
  std::size_t from = at + tag.size(), to = from;
  if (line[from] == '"') {
    ++from;
    to = line.find('"', from);
  } else {
    to = line.find_first_of(",}", from);
  }
  return line.substr(from, to - from);
}

}  // namespace

TEST(SceneRegression, TearSmallMatchesItsRecordedStateAndLastFrame) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_regression_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string scene = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";
  const auto result = fracture::test::runFracture("run " + scene + " -o " + dir.string() + " -q");
  ASSERT_EQ(result.exitCode, 0) << result.output;

  std::ifstream log(dir / "run.jsonl");
  std::string line, last;
  while (std::getline(log, line))
    if (line.find("\"frame\":") != std::string::npos) last = line;
  ASSERT_FALSE(last.empty());
  EXPECT_EQ(field(last, "frame"), "6");
  const int fragments = std::atoi(field(last, "fragments").c_str());
  const std::string hash = field(last, "state");

  const std::string golden = std::string(FRACTURE_SOURCE_DIR) + "/tests/golden/tear_small_last.png";
  const fs::path frame = dir / "frame_00006.png";
  if (std::getenv("FRACTURE_UPDATE_GOLDEN")) {
    fs::copy_file(frame, golden, fs::copy_options::overwrite_existing);
    fs::remove_all(dir);
    GTEST_SKIP() << "rewrote " << golden << "; record kFragments = " << fragments << ", kStateHash = \"" << hash
                 << "\"";
  }
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer build compiles the simulation differently; its bits, and so the exact
  // number of crumbs at the clamp, are not recorded.
  EXPECT_GE(fragments, 2) << "the slab tears off at the clamp";
#else
  // The slab tears off at the clamp (94% of the volume in one piece) and the clamped
  // root crumbles into small pieces (23, each under 1%).
  EXPECT_EQ(fragments, kFragments) << "the recorded fragment count";
  EXPECT_EQ(hash, kStateHash) << "the final state changed (same build, same inputs, other bits)";
#endif

  // The golden-image thresholds of tests/render/renderer_golden_test.cpp, for the same reasons
  // (Embree picks AVX-512 or AVX2 kernels by CPU: last bits of hit distances move).
  fracture::render::DiffThresholds t;
  t.fail = 0.02;
  t.failPercent = 1.0;
  t.hardFail = 0.3;
  const auto actual = fracture::render::readPng(frame.string()).image;
  const auto expected = fracture::render::readPng(golden).image;
  const auto diff = fracture::render::diffImages(actual, expected, t);
  EXPECT_NE(diff.status, fracture::render::ImageDiffResult::Status::Fail) << "last frame differs from " << golden;
  EXPECT_NE(diff.status, fracture::render::ImageDiffResult::Status::BadInput);
  EXPECT_TRUE(actual.width == expected.width && actual.height == expected.height) << "size differs from " << golden;
  fs::remove_all(dir);
}
