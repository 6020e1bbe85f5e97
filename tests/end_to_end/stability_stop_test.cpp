// The stability monitor through the CLI: a requested step above the stable bound stops
// the run with the cause and a step to try, exit code 3, and the frames so far kept.
#include <gtest/gtest.h>

#include "support/run_fracture.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>

namespace fs = std::filesystem;
using namespace fracture;

TEST(StabilityMonitor, StepAboveBoundStopsWithCauseAndSuggestion) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_unstable_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // The automatic step for this block is ~4e-5 s (fracture check); 1e-3 s is 25x over.
  std::ofstream(dir / "s.yaml") << "name: unstable\nduration: 0.5\nframe_rate: 100\n"
                                   "integrator: {time_step: 1.0e-3}\n"
                                   "materials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}\n"
                                   "bodies:\n  - shape: {type: box, size: [0.1, 0.1, 0.1]}\n    mesh_size: 0.05\n"
                                   "    material: m\n    velocity: [0, 0, -1]\n    angular_velocity: [3, 1, 0]\n";
  const auto [code, out] =
      test::runFracture("run -q --no-render " + (dir / "s.yaml").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find("simulation unstable at t = "), std::string::npos) << out;
  EXPECT_NE(out.find("Try integrator.time_step: "), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "out" / "frame_00000.ply"));
  std::ifstream log(dir / "out" / "run.jsonl");
  std::string last, line;
  while (std::getline(log, line)) last = line;
  EXPECT_NE(last.find("\"stopped\""), std::string::npos) << last;
  EXPECT_NE(last.find("\"exit_code\":3"), std::string::npos) << last;
}
