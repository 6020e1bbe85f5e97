// The scene's `measure:` section: typed, with file:line:column errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "app/scene/scene.hpp"
#include "sim/error.hpp"

namespace fs = std::filesystem;
using namespace fracture;

namespace {

const char* kBody = R"(materials:
  m: {youngs_modulus: 1.0e6, poisson_ratio: 0, density: 1000}
bodies:
  - shape: {type: box, size: [1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

// Writes a scene with the given measure section and loads it; returns the error text
// (empty on success) and the parsed probe.
std::string load(const std::string& measure, app::Scene* out = nullptr) {
  const fs::path p = fs::temp_directory_path() / ("fracture_probe_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(p) << kBody << measure;
  try {
    app::Scene s = app::loadScene(p.string());
    if (out) *out = s;
  } catch (const Error& e) {
    fs::remove(p);
    return e.what();
  }
  fs::remove(p);
  return "";
}

}  // namespace

TEST(ProbeLoader, ReadsTypedAxialFrequency) {
  app::Scene s;
  ASSERT_EQ(load("measure: {type: axial_frequency, amplitude: 2.0e-4, periods: 5, mode: discrete}\n", &s), "");
  ASSERT_TRUE(s.measure.has_value());
  EXPECT_EQ(s.measure->type, app::ProbeSpec::Type::AxialFrequency);
  EXPECT_DOUBLE_EQ(s.measure->amplitude, 2e-4);  // parsed exactly, no arithmetic
  EXPECT_DOUBLE_EQ(s.measure->periods, 5);
  EXPECT_TRUE(s.measure->discreteMode);
}

TEST(ProbeLoader, AbsentSectionMeansNoProbe) {
  app::Scene s;
  ASSERT_EQ(load("", &s), "");
  EXPECT_FALSE(s.measure.has_value());
}

TEST(ProbeLoader, UnknownTypeNamesFileLineAndChoices) {
  const std::string e = load("measure:\n  type: wobble\n");
  // Line 8 column 9: the value of `type` (7 lines of kBody, then "measure:").
  EXPECT_NE(e.find(":8:9: measure.type must be one of axial_frequency"), std::string::npos) << e;
}

TEST(ProbeLoader, UnknownKeyIsAnError) {
  const std::string e = load("measure: {type: cantilever, spans: 3}\n");
  EXPECT_NE(e.find("spans"), std::string::npos) << e;
}

TEST(ProbeLoader, TooFewPeriodsIsAnError) {
  const std::string e = load("measure: {type: axial_frequency, periods: 0.5}\n");
  EXPECT_NE(e.find("periods must be at least 1"), std::string::npos) << e;
}
