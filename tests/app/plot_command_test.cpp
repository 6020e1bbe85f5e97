// `fracture plot DIR` (app/run/plot_command.hpp): the run log's frame lines as series,
// and run.png drawn by gnuplot from them.
#include "app/run/plot_command.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "app/run/subprocess.hpp"
#include "render/png_io.hpp"
#include "sim/error.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using namespace fracture;

namespace {

fs::path scratch(const std::string& name) { return fracture::test::freshScratchFolder("plot_" + name); }

}  // namespace

// The series are the frame lines' numbers, in order; the header and a stop line are
// not frames, and a frame line missing a number names its line.
TEST(PlotCommand, ReadsEveryFrameLineOfTheRunLog) {
  const fs::path d = scratch("read");
  std::ofstream(d / "run.jsonl")
      << "{\"scene\":\"x\",\"integrator\":\"symplectic_euler\"}\n"
         "{\"frame\":0,\"time\":0,\"steps\":0,\"dt\":1e-05,\"kinetic\":2,\"elastic\":0,\"gravity\":-1,\"contact\":0,"
         "\"total\":1,\"nodes\":8,\"elements\":5,\"fragments\":1,\"fragment_volumes\":[1]}\n"
         "{\"frame\":1,\"time\":0.5,\"steps\":9,\"dt\":2e-05,\"kinetic\":1.5,\"elastic\":0.25,\"gravity\":-0.75,"
         "\"contact\":0.125,\"total\":1.125,\"nodes\":9,\"elements\":6,\"fragments\":3,\"fragment_volumes\":[1]}\n"
         "{\"stopped\":\"interrupted\",\"exit_code\":5}\n";
  const app::RunSeries s = app::readRunSeries((d / "run.jsonl").string());
  EXPECT_EQ(s.time, (std::vector<double>{0, 0.5}));
  EXPECT_EQ(s.kinetic, (std::vector<double>{2, 1.5}));
  EXPECT_EQ(s.elastic, (std::vector<double>{0, 0.25}));
  EXPECT_EQ(s.gravity, (std::vector<double>{-1, -0.75}));
  EXPECT_EQ(s.contact, (std::vector<double>{0, 0.125}));
  EXPECT_EQ(s.total, (std::vector<double>{1, 1.125}));
  EXPECT_EQ(s.fragments, (std::vector<double>{1, 3}));
  EXPECT_EQ(s.dt, (std::vector<double>{1e-05, 2e-05}));
  std::ofstream(d / "run.jsonl", std::ios::app) << "{\"frame\":2,\"time\":1}\n";
  try {
    app::readRunSeries((d / "run.jsonl").string());
    ADD_FAILURE() << "a frame line without its numbers was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("run.jsonl:5: frame line without a number for \"kinetic\""), std::string::npos)
        << e.what();
  }
  fs::remove_all(d);
}

// A real run's folder gets run.png, a 960x960 picture with the plot's lines in it; a
// folder without a run log exits 2.
TEST(PlotCommand, WritesRunPngFromARealRun) {
  if (!app::findProgram("gnuplot")) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  const fs::path d = scratch("run");
  auto r = test::runFracture({"run", "-q", "--no-render", "--frames", "3", "--outputs", "ply",
                              FRACTURE_SOURCE_DIR "/scenes/regression/tear_small.yaml", "-o", (d / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  r = test::runFracture({"plot", (d / "out").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto png = render::readPng((d / "out" / "run.png").string());
  EXPECT_EQ(png.image.width, 960);
  EXPECT_EQ(png.image.height, 960);
  std::set<std::array<uint8_t, 3>> colours;  // white paper, black axes, the series' colours
  for (std::size_t i = 0; i + 2 < png.image.rgb.size(); i += 3)
    colours.insert({png.image.rgb[i], png.image.rgb[i + 1], png.image.rgb[i + 2]});
  EXPECT_GT(colours.size(), 6u);
  for (const auto& e : fs::directory_iterator(d / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  r = test::runFracture({"plot", d.string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("run.jsonl: cannot read the run log"), std::string::npos) << r.output;
  fs::remove_all(d);
}
