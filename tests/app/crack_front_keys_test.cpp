// The crack-front keys of a scene's `fracture` section (docs/crack_fronts.md): read into
// the fracture settings, and bad values named with file, line, key and exit code 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "app/scene/scene.hpp"
#include "support/run_fracture.hpp"

namespace fs = std::filesystem;

namespace {

std::string scene(const std::string& fracture) {
  return "name: t\nduration: 0.01\nmaterials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000, toughness: 10}\n"
         "bodies:\n  - shape: {type: box, size: [0.1, 0.1, 0.1]}\n    mesh_size: 0.05\n    material: m\n"
         "fracture: {" + fracture + "}\n";
}

TEST(CrackFrontKeys, AreReadWithThePapersDefaults) {
  const fracture::app::Scene none = fracture::app::parseScene(scene(""), "t.yaml");
  EXPECT_EQ(none.fracture.initiationFactor, 1.0);
  EXPECT_EQ(none.fracture.regrowthPasses, 0);
  const fracture::app::Scene set = fracture::app::parseScene(scene("initiation_factor: 1.5, regrowth_passes: 4"), "t.yaml");
  EXPECT_EQ(set.fracture.initiationFactor, 1.5);
  EXPECT_EQ(set.fracture.regrowthPasses, 4);
}

TEST(CrackFrontKeys, BadValuesNameFileLineKeyAndExitTwo) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_crack_front_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& [keys, expected] : {
           std::pair<std::string, std::string>{"initiation_factor: 0.5", "t.yaml:9:"},
           {"initiation_factor: 0.5", "fracture.initiation_factor must be at least 1"},
           {"regrowth_passes: -1", "fracture.regrowth_passes"},
           {"regrowth_passes: 1.5", "fracture.regrowth_passes"},
       }) {
    std::ofstream(dir / "t.yaml") << scene(keys);
    const fracture::test::CommandResult r = fracture::test::runFracture("check " + (dir / "t.yaml").string());
    EXPECT_EQ(r.exitCode, 2) << keys << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected '" << expected << "' in: " << r.output;
  }
  fs::remove_all(dir);
}

}  // namespace
