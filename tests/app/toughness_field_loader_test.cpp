// A material's toughness_field read from a scene (app/scene/toughness_field_loader.hpp):
// boxes, polylines and a surface factor from a PLY reach the nodes of the built body,
// `fracture check` reports them, and bad input names the file, line, key and exits 2.
#include "app/scene/toughness_field_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/fracture_threshold.hpp"
#include "sim/error.hpp"
#include "sim/toughness_field.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fracture::app {
namespace {

namespace fs = std::filesystem;

fs::path scratch() { return test::scratchFolder("toughness_field_loader_test"); }

// A square in z = 0.5 over x in [-0.15, 0.15], y in [-0.1, 0.1], with the factor
// 1 + 2 (x + 0.15) at its corners (1 to 1.6), or `third` at the third vertex.
void writeMask(const fs::path& p, const std::string& third = "1.6") {
  std::ofstream(p) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                      "property float z\nproperty float factor\nelement face 2\n"
                      "property list uchar int vertex_indices\nend_header\n"
                      "-0.15 -0.1 0.5 1\n0.15 -0.1 0.5 1.6\n0.15 0.1 0.5 "
                   << third << "\n-0.15 0.1 0.5 1\n3 0 1 2\n3 0 2 3\n";
}

// A 0.3 x 0.1 x 0.1 m bar on a 0.05 m grid, centred at z = 0.5, strength 2e5 Pa.
std::string scene(const std::string& field) {
  return "name: t\nduration: 0.01\nmaterials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000, strength: 2.0e5, "
         "toughness_field: " +
         field +
         "}\nbodies:\n  - shape: {type: box, size: [0.3, 0.1, 0.1]}\n    mesh_size: 0.05\n    mesher: structured\n"
         "    material: m\n    position: [0, 0, 0.5]\n";
}

fs::path writeScene(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / (name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

// Every node of the built body: tau_n = strength A_n times the field. The surface
// factor is linear in x on the square, so its interpolation is exact up to rounding
// (1e-12 relative); the box [0.05, 0.15] in x halves it on top (first box listed wins
// over the second, which would make it 0.1).
TEST(ToughnessFieldLoader, BoxesAndSurfaceFactorReachTheNodes) {
  writeMask(scratch() / "mask.ply");
  const Scene s = loadScene(writeScene(
      "field", scene("{surface_factor: {path: mask.ply, property: factor}, boxes: [{min: [0.049, -1, 0], max: [1, 1, 1], "
                     "factor: 0.5}, {min: [0, -1, 0], max: [1, 1, 1], factor: 0.1}]}"))
                            .string());
  const BuiltWorld built = buildWorld(s);
  const sim::Body& b = built.world.bodies[0];
  int inBox = 0;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    const auto node = static_cast<int32_t>(n);
    const double x = b.mesh.material[n].x();
    const double box = x >= 0.049 ? 0.5 : (x >= 0 ? 0.1 : 1.0);
    inBox += x >= 0.049;
    const double expected = 2e5 * sim::nodeCrossSection(b.mesh, node) * (1 + 2 * (x + 0.15)) * box;
    EXPECT_NEAR(sim::nodeThreshold(b.mesh, b.materials(), node), expected, 1e-12 * expected) << "node at x " << x;
  }
  EXPECT_EQ(inBox, 3 * 3 * 3);  // the grid planes x = 0.05, 0.1 and 0.15, of 3 x 3 nodes each
}

// An L in the plane y = 0 through the bar's grid nodes (x, y, z on multiples of 0.05 m,
// the bar over x in [-0.15, 0.15], y in [-0.05, 0.05], z in [0.45, 0.55]): from
// (-0.1, 0, 0.5) to (0.05, 0, 0.5), then up to (0.05, 0, 0.7); half width 0.06, so a
// node one grid step (0.05) from a segment is in the band and one diagonal step (0.0707)
// is not. Counted by hand: 5 nodes around each of the 4 on the first leg (x = -0.1 to
// 0.05: on it and 0.05 off in y or z), 1 past its free end (x = -0.15), 1 past the
// corner along x (0.1, 0, 0.5), and at z = 0.55 the 3 more the second leg takes,
// (0.1, 0, 0.55) and (0.05, +-0.05, 0.55): 25 nodes with the factor 0.5.
TEST(ToughnessFieldLoader, PolylineReachesTheNodes) {
  const Scene s = loadScene(
      writeScene("polyline", scene("{polylines: [{points: [[-0.1, 0, 0.5], [0.05, 0, 0.5], [0.05, 0, 0.7]], width: "
                                   "0.12, factor: 0.5}]}"))
          .string());
  const auto& lines = s.materials.at("m").toughnessField->settings().weakPolylines;
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].points.size(), 3u);
  EXPECT_EQ(lines[0].points[2], sim::Vec3(0.05, 0, 0.7));
  const BuiltWorld built = buildWorld(s);
  const sim::Body& b = built.world.bodies[0];
  int weakened = 0;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    const auto node = static_cast<int32_t>(n);
    const double full = 2e5 * sim::nodeCrossSection(b.mesh, node);
    const double tau = sim::nodeThreshold(b.mesh, b.materials(), node);
    const bool inBand = sim::ToughnessField::polylineDistance(lines[0], b.mesh.material[n]) <= 0.06;
    EXPECT_NEAR(tau, inBand ? 0.5 * full : full, 1e-12 * full) << "node at " << b.mesh.material[n].transpose();
    weakened += inBand;
  }
  EXPECT_EQ(weakened, 25);
}

TEST(ToughnessFieldLoader, CheckReportsBoxesPolylinesAndTheSurface) {
  writeMask(scratch() / "mask.ply");
  const auto r = test::runFracture(
      "check " + writeScene("report", scene("{surface_factor: {path: mask.ply, property: factor}, boxes: [{min: [0, "
                                            "0, 0], max: [1, 1, 1], factor: 0.5}, {min: [0, 0, 0], max: [1, 1, 1], "
                                            "factor: 0.5}], polylines: [{points: [[0, 0, 0], [1, 0, 0]], width: "
                                            "0.01, factor: 0.5}]}"))
                     .string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("times a toughness field (1 weak polyline; 2 boxes; surface factor on 2 triangles, 4 "
                          "vertices)"),
            std::string::npos)
      << r.output;
}

TEST(ToughnessFieldLoader, BadInputNamesFileLineKeyAndExitsTwo) {
  writeMask(scratch() / "mask.ply");
  writeMask(scratch() / "negative.ply", "-0.5");
  struct Bad {
    std::string field, expected;
  };
  for (const Bad& b : {
           Bad{"{surface_factor: {path: nothere.ply, property: factor}}",
               "materials.m.toughness_field.surface_factor.path names no file: "},
           Bad{"{surface_factor: {path: mask.ply, property: strength}}",
               "mask.ply:3: the vertex element has no property 'strength' (it has x, y, z, factor) (for "
               "materials.m.toughness_field.surface_factor, "},
           Bad{"{surface_factor: {path: negative.ply, property: factor}}",
               "negative.ply:13: vertex 2's property 'factor' must be > 0 (a factor on the toughness), got -0.5 "
               "(for materials.m.toughness_field.surface_factor, "},
           Bad{"{surface_factor: {path: mask.ply}}", "materials.m.toughness_field.surface_factor.property"},
           Bad{"{boxes: [{min: [0, 0, 0], max: [1, 1, 1], factor: 0}]}",
               "materials.m.toughness_field.boxes[0].factor must be > 0"},
           Bad{"{boxes: [{min: [0, 0, 0], max: [1, 0, 1], factor: 0.5}]}",
               "materials.m.toughness_field.boxes[0].max must exceed min in x, y and z"},
           Bad{"{boxes: []}", "materials.m.toughness_field.boxes must list at least one box"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5], [0.1, 0, 0.5]], width: 0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].points[2] repeats points[1]: a segment must have a length "
               "> 0"},
       }) {
    const auto r = test::runFracture("check " + writeScene("t", scene(b.field)).string());
    EXPECT_EQ(r.exitCode, 2) << b.field << ": " << r.output;
    EXPECT_NE(r.output.find(b.expected), std::string::npos) << "expected '" << b.expected << "' in: " << r.output;
    // The scene's line (the material's, line 4) with its column, or the PLY's line.
    EXPECT_NE(r.output.find("t.yaml:4:"), std::string::npos) << r.output;
  }
}

// The rest of a polyline's bad input, read in process (the executable turns the same
// error into exit 2, as the repeated point above shows): the message names the file,
// the line of the field and the key, and the error is an input error (exit code 2).
TEST(ToughnessFieldLoader, BadPolylineNamesFileLineKeyAndIsAnInputError) {
  struct Bad {
    std::string field, expected;
  };
  for (const Bad& b : {
           Bad{"{polylines: []}", "materials.m.toughness_field.polylines must list at least one polyline"},
           Bad{"{polylines: [{points: [[0, 0, 0.5]], width: 0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].points must list at least 2 points [x, y, z] (the ends of a "
               "segment), got 1"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], width: 0, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].width must be > 0, got 0"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], width: -0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].width must be > 0, got -0.01"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], width: 0.01, factor: 0}]}",
               "materials.m.toughness_field.polylines[0].factor must be > 0, got 0"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], width: 0.01, factor: -1}]}",
               "materials.m.toughness_field.polylines[0].factor must be > 0, got -1"},
           Bad{"{polylines: [{points: [[0, zero, 0.5], [0.1, 0, 0.5]], width: 0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].points[0][1] must be a finite number, got 'zero'"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], width: wide, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].width must be a finite number, got 'wide'"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, .nan]], width: 0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].points[1][2] must be a finite number, got '.nan'"},
           Bad{"{polylines: [{points: [[0, 0], [0.1, 0, 0.5]], width: 0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].points[0] must be a list of three numbers [x, y, z], got a "
               "list"},
           Bad{"{polylines: [{points: 3, width: 0.01, factor: 0.5}]}",
               "materials.m.toughness_field.polylines[0].points must be a list of points [x, y, z], got '3'"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], factor: 0.5}]}",
               "missing required key materials.m.toughness_field.polylines[0].width"},
           Bad{"{polylines: [{points: [[0, 0, 0.5], [0.1, 0, 0.5]], width: 0.01, factor: 0.5, widht: 1}]}",
               "unknown key materials.m.toughness_field.polylines[0].widht; expected one of: factor points width"},
       }) {
    const fs::path file = writeScene("t", scene(b.field));
    try {
      loadScene(file.string());
      ADD_FAILURE() << b.field << ": read without error";
    } catch (const Error& e) {
      EXPECT_EQ(e.exitCode(), 2) << b.field;
      const std::string message = e.what();
      EXPECT_NE(message.find(b.expected), std::string::npos) << "expected '" << b.expected << "' in: " << message;
      EXPECT_EQ(message.rfind(file.string() + ":4:", 0), 0u) << message;  // file, line and column first
    }
  }
}

}  // namespace
}  // namespace fracture::app
