// `fracture sweep --runner slurm` (app/sweep/slurm_runner.cpp) against a real one-node
// Slurm started on this machine (tests/slurm/start_local_slurm.sh: munged, slurmctld,
// slurmd on loopback): a two-variant sweep goes in as one job array and the gathered
// table has both variants finished; with --render-tasks the frames come from a second
// array of `fracture render` tasks, byte-identical to a rendered run of the same
// variant. Skipped, saying why, where Slurm cannot start (not root, packages missing);
// the daemons are stopped at the end.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/run/subprocess.hpp"
#include "app/sweep/run_summary.hpp"
#include "support/csv_table.hpp"
#include "support/run_fracture.hpp"
#include "support/file_text.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kScripts = std::string(FRACTURE_SOURCE_DIR) + "/tests/slurm/";

class LocalSlurm : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fracture_slurm_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    const auto r = fracture::app::runProgram({kScripts + "start_local_slurm.sh", (dir_ / "slurm").string()}, true);
    if (r.exitCode == 77) GTEST_SKIP() << r.output;
    ASSERT_EQ(r.exitCode, 0) << r.output;
    started_ = true;
    ::setenv("SLURM_CONF", (dir_ / "slurm" / "slurm.conf").c_str(), 1);
  }
  void TearDown() override {
    if (started_) fracture::app::runProgram({kScripts + "stop_local_slurm.sh", (dir_ / "slurm").string()});
    ::unsetenv("SLURM_CONF");
    fs::remove_all(dir_);
  }
  // tear_small at toughness 5 and 9, as DIR/NAME.yaml, running into DIR/sweep.
  fs::path writeSweep(const std::string& name) const {
    const std::string base = std::string(FRACTURE_SOURCE_DIR) + "/scenes/regression/tear_small.yaml";
    const fs::path sweep = dir_ / (name + ".yaml");
    std::ofstream(sweep) << "name: " << name << "\nbase: " << base << "\noutput: " << (dir_ / "sweep").string()
                         << "\nlist:\n  materials.clay.toughness: [5, 9]\n";
    return sweep;
  }
  fs::path dir_;
  bool started_ = false;
};

using fracture::test::slurp;

}  // namespace

TEST_F(LocalSlurm, ATwoVariantSweepRunsAsOneJobArrayAndIsGathered) {
  const fs::path sweep = writeSweep("two");
  const auto r = fracture::test::runFracture({"sweep", sweep.string(), "--runner", "slurm", "--time", "5", "--mem",
                                              "1000", "--frames", "2", "--no-render"});
  ASSERT_EQ(r.exitCode, 0) << r.output << "\nslurmctld log:\n" << slurp(dir_ / "slurm" / "log" / "slurmctld.log");
  EXPECT_NE(r.output.find("submitted job array"), std::string::npos) << r.output;
  const auto rows = fracture::test::readCsv(slurp(dir_ / "sweep" / "sweep.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("materials.clay.toughness"), "5");
  EXPECT_EQ(rows[1].at("materials.clay.toughness"), "9");
  for (const char* name : {"two_0", "two_1"}) {
    const auto s = fracture::app::readRunSummary((dir_ / "sweep" / name).string());
    EXPECT_EQ(s.lastFrame, 2) << name << "\n" << slurp(dir_ / "sweep" / "logs" / (std::string(name) + ".log"));
    EXPECT_FALSE(s.stopped) << s.stopReason;
  }
  for (const auto& row : rows) {  // each task recorded its run: finished, exit code 0
    EXPECT_EQ(row.at("frames"), "2/2") << row.at("variant");
    EXPECT_EQ(row.at("exit_code"), "0") << row.at("variant") << ": " << row.at("message");
    EXPECT_FALSE(row.at("steps").empty());
  }
}

TEST_F(LocalSlurm, RenderTasksDrawTheFramesARenderedRunWould) {
  // Simulated without pictures by the first array, drawn by `fracture render DIR
  // --frames A:B` tasks of the second (2 frames each: 0:1 and 2:2 per variant); every
  // PNG must be the bytes `fracture run` writes for the same variant scene.
  const fs::path sweep = writeSweep("pics");
  const auto r = fracture::test::runFracture({"sweep", sweep.string(), "--runner", "slurm", "--time", "5", "--frames",
                                              "2", "--render-tasks", "--frames-per-task", "2"});
  ASSERT_EQ(r.exitCode, 0) << r.output << "\nslurmctld log:\n" << slurp(dir_ / "slurm" / "log" / "slurmctld.log");
  EXPECT_NE(r.output.find("submitted render array"), std::string::npos) << r.output;
  for (const char* name : {"pics_0", "pics_1"}) {
    const fs::path ref = dir_ / (std::string("ref_") + name);
    const auto run = fracture::test::runFracture({"run", "-q", (dir_ / "sweep" / "variants" / (std::string(name) + ".yaml")).string(),
                                                  "--frames", "2", "-o", ref.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output;
    for (int f = 0; f <= 2; ++f) {
      const std::string png = "frame_0000" + std::to_string(f) + ".png";
      ASSERT_TRUE(fs::exists(dir_ / "sweep" / name / png)) << name << "/" << png << " was not rendered";
      EXPECT_EQ(slurp(dir_ / "sweep" / name / png), slurp(ref / png)) << name << "/" << png;
    }
  }
}
