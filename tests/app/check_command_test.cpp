// `fracture check`: what it says about the step is what a run does.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

double number(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) {
    ADD_FAILURE() << "no match for " << pattern << " in:\n" << text;
    return 0;
  }
  return std::stod(m[1].str());
}

// The bowls' gmsh mesh: a few flat elements hold its first step (docs/integrators.md).
std::string bowlScene(const std::string& integrator) {
  return "materials:\n  clay: {lambda: 2.65e6, mu: 3.97e6, phi: 264, psi: 397, density: 1200, toughness: 33.1}\n"
         "integrator:\n  method: imex\n  time_step: auto\n" +
         integrator +
         "bodies:\n  - shape: {type: bowl, radius: 0.1, thickness: 0.015}\n    mesh_size: 0.015\n"
         "    material: clay\n    position: [0, 0, 0.3]\nobstacles:\n  - type: plane\n    point: [0, 0, 0]\n"
         "    normal: [0, 0, 1]\n";
}

}  // namespace

// The mass the check says 4x the step costs is the mass a run with target_fraction 4 adds
// at the start: both cap the elements by one law (World::elementOmegaSqCap, scaleMasses).
TEST(CheckCommand, MassForALongerStepIsWhatMassScalingAdds) {
  const fs::path d = fracture::test::scratchFolder("check_command");
  std::ofstream(d / "plain.yaml") << bowlScene("");
  std::ofstream(d / "scaled.yaml") << bowlScene("  mass_scaling: {target_fraction: 4}\n");
  const auto plain = fracture::test::runFracture({"check", (d / "plain.yaml").string()});
  const auto scaled = fracture::test::runFracture({"check", (d / "scaled.yaml").string()});
  ASSERT_EQ(plain.exitCode, 0) << plain.output;
  ASSERT_EQ(scaled.exitCode, 0) << scaled.output;
  const double ratio = number(plain.output, R"(the largest bound is ([0-9.e+]+)x the median)");
  const double share = number(plain.output, R"(for 4x this step they need ([0-9.e+-]+)% of its mass)") / 100;
  const double own = number(plain.output, R"(mass ([0-9.e+-]+) kg)");
  const double added = number(scaled.output, R"(added now ([0-9.e+-]+) kg)");
  // gmsh's flat elements stand far above the median (200x on this mesh); 4 leaves room
  // for a mesher that makes them less flat, and still says they are the outliers.
  EXPECT_GT(ratio, 4);
  EXPECT_GT(share, 0);  // the step is the stiffest element's, so 4x it must scale that one
  // Printed to 3 significant digits (the share) and 6 (the masses): 0.5% apart at most.
  EXPECT_NEAR(added / own, share, 5e-3 * share) << plain.output << scaled.output;
  fs::remove_all(d);
}
