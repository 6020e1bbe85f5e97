// `fracture sweep` on the local runner: each variant gives the same bits as its own
// `fracture run`; a variant that fails is reported and the others finish; a sweep
// stopped by SIGTERM and started again finishes only what was unfinished.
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
#include "support/run_fracture.hpp"

namespace fs = std::filesystem;
using fracture::app::readRunSummary;

namespace {

const std::string kBase = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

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
  const auto r = fracture::test::runFracture({"sweep", sweep, "--frames", "3", "--no-render", "--jobs", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const char* toughness[] = {"5", "3", "8", "20"};
  for (int i = 0; i < 4; ++i) {
    const auto s = readRunSummary((dir_ / "sweep" / ("tiny_" + std::to_string(i))).string());
    ASSERT_EQ(s.lastFrame, 3) << i;
    EXPECT_FALSE(s.state.empty());
    EXPECT_EQ(s.state, separateRunState(toughness[i], "3")) << "variant " << i << " (toughness " << toughness[i] << ")";
  }
  // The table: a header and one row per variant, each with exit code 0.
  std::istringstream csv(slurp(dir_ / "sweep" / "sweep.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("variant,materials.clay.toughness,fragments,pieces_over_1pct,energy_J,steps,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    EXPECT_NE(line.find(",3/3,"), std::string::npos) << line;  // frames reached / planned
    EXPECT_NE(line.find(",0,"), std::string::npos) << line;    // exit code
  }
  EXPECT_EQ(rows, 4);
  EXPECT_NE(r.output.find("| tiny_3 | 20 |"), std::string::npos) << "the table is printed too:\n" << r.output;
}

TEST_F(SweepRunTest, AFailingVariantIsReportedAndTheOthersFinish) {
  // A budget of 10 elements is refused before meshing (exit 2) at run time.
  const std::string sweep = sweepFile("list:\n  limits.max_elements: [100000, 10]\n");
  const auto r = fracture::test::runFracture({"sweep", sweep, "--frames", "2", "--no-render"});
  EXPECT_EQ(r.exitCode, 2) << "the sweep exits with the failed variant's code:\n" << r.output;
  EXPECT_EQ(readRunSummary((dir_ / "sweep" / "tiny_0").string()).lastFrame, 2) << r.output;
  const std::string csv = slurp(dir_ / "sweep" / "sweep.csv");
  const std::size_t row = csv.find("\ntiny_1,10,");
  ASSERT_NE(row, std::string::npos) << csv;
  const std::string line = csv.substr(row + 1, csv.find('\n', row + 1) - row - 1);
  EXPECT_NE(line.find(",2,"), std::string::npos) << line;             // its exit code
  EXPECT_NE(line.find("max_elements"), std::string::npos) << line;   // and the run's own message
}

TEST_F(SweepRunTest, AKilledSweepRunAgainFinishesOnlyTheUnfinishedVariants) {
  const std::string sweep = sweepFile("list:\n  materials.clay.toughness: [5, 6, 7]\n");
  const std::string log = (dir_ / "first.log").string();
  const pid_t pid = fracture::app::startChild(
      {FRACTURE_BINARY, "sweep", sweep, "--jobs", "1", "--no-render", "--frames", "12"}, log);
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
  ASSERT_LT(second.lastFrame, 12) << "the second variant was stopped before its end";
  ASSERT_FALSE(fs::exists(out / "tiny_2" / "run.jsonl")) << "the third had not started";
  const std::string firstLog = slurp(out / "tiny_0" / "run.jsonl");

  const auto again = fracture::test::runFracture({"sweep", sweep, "--jobs", "1", "--no-render", "--frames", "12"});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  EXPECT_NE(again.output.find("done already, skipped: tiny_0\n"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("tiny_1: resuming from its checkpoint"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("tiny_2: started"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("tiny_0: started"), std::string::npos) << again.output;
  EXPECT_EQ(slurp(out / "tiny_0" / "run.jsonl"), firstLog) << "the finished variant was not run again";
  // The resumed variant ends in the bits of one never stopped.
  EXPECT_EQ(readRunSummary((out / "tiny_1").string()).state, separateRunState("6", "12"));
}
