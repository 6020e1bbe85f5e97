// integrator.mass_scaling (sim/mass_scaling.hpp) through the real executable: the
// default, `off`, a map of settings, and bad values (exit 2, the key named).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/run_fracture.hpp"

namespace fs = std::filesystem;

namespace {

const char* kScene = R"(name: ok
duration: 0.01
INTEGRATOR
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

fracture::test::CommandResult check(const std::string& integrator) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_mass_scaling_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string text = kScene;
  text.replace(text.find("INTEGRATOR"), 10, integrator);
  const fs::path scene = dir / "scene.yaml";
  std::ofstream(scene) << text;
  return fracture::test::runFracture("check " + scene.string());
}

TEST(MassScalingScene, DefaultsToHalfTheFirstStepAndOnePercent) {
  const auto r = check("");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(0.5 of the first), at most 0.01 of each body's mass added; added now 0 kg"),
            std::string::npos)
      << r.output;
}

TEST(MassScalingScene, OffAndSettingsAreRead) {
  auto r = check("integrator: {mass_scaling: off}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("mass scaling: off"), std::string::npos) << r.output;
  r = check("integrator: {mass_scaling: {target_fraction: 0.25, max_added_mass: 0.02}}");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("(0.25 of the first), at most 0.02 of each"), std::string::npos) << r.output;
}

TEST(MassScalingScene, BadValuesNameTheKeyAndExitTwo) {
  const std::pair<const char*, const char*> cases[] = {
      {"integrator: {mass_scaling: maybe}", "integrator.mass_scaling must be true or false"},
      {"integrator: {mass_scaling: {target_fraction: 2}}", "target_fraction must be in (0, 1]"},
      {"integrator: {mass_scaling: {target_fraction: -1}}", "target_fraction must be > 0"},
      {"integrator: {mass_scaling: {max_added_mass: 5}}", "max_added_mass must be a fraction"},
      {"integrator: {mass_scaling: {budget: 0.1}}", "unknown key"},
  };
  for (const auto& [yaml, expected] : cases) {
    const auto r = check(yaml);
    EXPECT_EQ(r.exitCode, 2) << yaml << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << yaml << ": " << r.output;
  }
}

}  // namespace
