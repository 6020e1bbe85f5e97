// `fracture sweep` (app/sweep/sweep_command.cpp) on the local runner: each variant gives the same bits as its own
// `fracture run`; a variant that fails is reported and the others finish, and once its
// value is mended only it runs again; a sweep stopped by SIGTERM and started again
// finishes only what was unfinished.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "app/sweep/child_process.hpp"
#include "app/sweep/run_summary.hpp"
#include "support/csv_table.hpp"
#include "support/run_fracture.hpp"
#include "support/file_text.hpp"

namespace fs = std::filesystem;
using fracture::app::readRunSummary;

namespace {

const std::string kBase = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";
// Frames per variant: fewer in the sanitizer build, which runs the simulation about ten
// times slower (the tests stay under a minute there); the checks are the same.
#if defined(__SANITIZE_ADDRESS__)
const std::string kFrames = "1", kKilledFrames = "4";
#else
const std::string kFrames = "3", kKilledFrames = "12";
#endif

using fracture::test::slurp;

class SweepRunTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fracture_sweep_run_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string sweepFile(const std::string& body) {
    const std::string path = (dir_ / "tiny.yaml").string();
    std::ofstream(path) << "name: tiny\nbase: " << kBase << "\noutput: " << (dir_ / "sweep").string() << "\n"
                        << body;
    return path;
  }
  // tear_small with its toughness replaced, run on its own.
  std::string separateRunState(const std::string& toughness, const std::string& frames) {
    std::string text = slurp(kBase);
    const std::size_t at = text.find("toughness: 5");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, 12, "toughness: " + toughness);
    const fs::path scene = dir_ / ("alone_" + toughness + ".yaml"), out = dir_ / ("alone_" + toughness);
    std::ofstream(scene) << text;
    const auto r = fracture::test::runFracture(
        {"run", scene.string(), "-o", out.string(), "--frames", frames, "--no-render", "-q"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return readRunSummary(out.string()).state;
  }
  fs::path dir_;
};

}  // namespace

TEST_F(SweepRunTest, FourVariantsGiveTheBitsOfFourSeparateRuns) {
  const std::string sweep = sweepFile("list:\n  materials.clay.toughness: [5, 3, 8, 20]\n");
  const auto r = fracture::test::runFracture({"sweep", sweep, "--frames", kFrames, "--no-render", "--jobs", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const char* toughness[] = {"5", "3", "8", "20"};
  for (int i = 0; i < 4; ++i) {
    const auto s = readRunSummary((dir_ / "sweep" / ("tiny_" + std::to_string(i))).string());
    ASSERT_EQ(s.lastFrame, std::stoi(kFrames)) << i;
    EXPECT_FALSE(s.state.empty());
    EXPECT_EQ(s.state, separateRunState(toughness[i], kFrames)) << "variant " << i << ", toughness " << toughness[i];
  }
  // The table: one row per variant, each finished with exit code 0.
  const std::string csv = slurp(dir_ / "sweep" / "sweep.csv");
  EXPECT_EQ(csv.rfind("variant,materials.clay.toughness,fragments,pieces_over_1pct,energy_J,steps,", 0), 0u) << csv;
  const auto rows = fracture::test::readCsv(csv);
  ASSERT_EQ(rows.size(), 4u) << csv;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i].at("variant"), "tiny_" + std::to_string(i));
    EXPECT_EQ(rows[i].at("materials.clay.toughness"), toughness[i]);
    EXPECT_EQ(rows[i].at("frames"), kFrames + "/" + kFrames);
    EXPECT_EQ(rows[i].at("exit_code"), "0");
    const auto run = readRunSummary((dir_ / "sweep" / rows[i].at("variant")).string());
    EXPECT_EQ(rows[i].at("fragments"), std::to_string(run.fragments));
  }
  EXPECT_NE(r.output.find("| tiny_3 | 20 |"), std::string::npos) << "the table is printed too:\n" << r.output;
}

TEST_F(SweepRunTest, AFailingVariantIsReportedAndTheOthersFinish) {
  // A budget of 10 elements is refused before meshing (exit 2) at run time.
  const std::string sweep = sweepFile("list:\n  limits.max_elements: [100000, 10]\n");
  const auto r = fracture::test::runFracture({"sweep", sweep, "--frames", kFrames, "--no-render"});
  EXPECT_EQ(r.exitCode, 2) << "the sweep exits with the failed variant's code:\n" << r.output;
  EXPECT_EQ(readRunSummary((dir_ / "sweep" / "tiny_0").string()).lastFrame, std::stoi(kFrames)) << r.output;
  const auto rows = fracture::test::readCsv(slurp(dir_ / "sweep" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("exit_code"), "0");
  EXPECT_EQ(rows[0].at("frames"), kFrames + "/" + kFrames);
  EXPECT_EQ(rows[1].at("limits.max_elements"), "10");
  EXPECT_EQ(rows[1].at("exit_code"), "2");
  EXPECT_NE(rows[1].at("message").find("max_elements"), std::string::npos) << "the run's own message";

  // Mend the failing value: run again, only that variant runs (its scene changed), and
  // now it finishes.
  sweepFile("list:\n  limits.max_elements: [100000, 20000]\n");
  const auto again = fracture::test::runFracture({"sweep", sweep, "--frames", kFrames, "--no-render"});
  EXPECT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("done already, skipped: tiny_0\n"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("tiny_1: started"), std::string::npos) << again.output;
  EXPECT_EQ(readRunSummary((dir_ / "sweep" / "tiny_1").string()).lastFrame, std::stoi(kFrames));
}

TEST_F(SweepRunTest, AKilledSweepRunAgainFinishesOnlyTheUnfinishedVariants) {
  const std::string sweep = sweepFile("list:\n  materials.clay.toughness: [5, 6, 7]\n");
  const std::string log = (dir_ / "first.log").string();
  const pid_t pid = fracture::app::startChild(
      {FRACTURE_BINARY, "sweep", sweep, "--jobs", "1", "--no-render", "--frames", kKilledFrames}, log);
  // Stop it once the first variant is done and the second has a checkpoint.
  const fs::path out = dir_ / "sweep";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(fs::exists(out / "status" / "tiny_0.json") && fs::exists(out / "tiny_1" / "checkpoint.bin")) &&
         std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 6) << "interrupted: " << slurp(log);
  const auto second = readRunSummary((out / "tiny_1").string());
  ASSERT_LT(second.lastFrame, std::stoi(kKilledFrames)) << "the second variant was stopped before its end";
  ASSERT_FALSE(fs::exists(out / "tiny_2" / "run.jsonl")) << "the third had not started";
  const std::string firstLog = slurp(out / "tiny_0" / "run.jsonl");

  const auto again =
      fracture::test::runFracture({"sweep", sweep, "--jobs", "1", "--no-render", "--frames", kKilledFrames});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("done already, skipped: tiny_0\n"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("tiny_1: resuming from its checkpoint"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("tiny_2: started"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("tiny_0: started"), std::string::npos) << again.output;
  EXPECT_EQ(slurp(out / "tiny_0" / "run.jsonl"), firstLog) << "the finished variant was not run again";
  // The resumed variant ends in the bits of one never stopped.
  EXPECT_EQ(readRunSummary((out / "tiny_1").string()).state, separateRunState("6", kKilledFrames));
}
