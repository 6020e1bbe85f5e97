// `fracture study` through the real executable: the files it writes and what they hold.
// gnuplot is optional (the PNG is not checked), so CI needs no plotting package.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "support/run_fracture.hpp"
#include "support/file_text.hpp"

namespace fs = std::filesystem;

namespace {

using fracture::test::slurp;

}  // namespace

TEST(StudyCommand, WritesCsvAndMarkdownWithOrders) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_study_" + std::to_string(::getpid()));
  const auto r = fracture::test::runFracture("study " + std::string(FRACTURE_SOURCE_DIR) +
                                             "/scenes/benchmarks/axial_bar.yaml --structured --mesh-sizes 0.1 "
                                             "--step-factors 0.8 0.4 0.2 -q -o " + dir.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string csv = slurp(dir / "study.csv"), md = slurp(dir / "study.md");
  // One header and one row per run (3 factors x 1 mesh x 1 quantity).
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;
  EXPECT_NE(csv.find("axial_bar,symplectic_euler,0.8,0.1,60,"), std::string::npos) << csv;
  EXPECT_NE(md.find("## Measured convergence orders"), std::string::npos) << md;
  EXPECT_NE(md.find("| symplectic_euler | axial_frequency | time |"), std::string::npos) << md;
  fs::remove_all(dir);
}

TEST(StudyCommand, UnknownIntegratorIsBadInput) {
  const auto r = fracture::test::runFracture("study " + std::string(FRACTURE_SOURCE_DIR) +
                                             "/scenes/benchmarks/axial_bar.yaml --integrators leapfrog -q -o " +
                                             (fs::temp_directory_path() / "fracture_study_bad").string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("--integrators"), std::string::npos) << r.output;
}
