// A body's `regions:` and CSG operands' `material:` (app/scene/material_regions.hpp):
// each element has the material its centroid's region says, counted here
// independently of the loader; malformed regions exit 2 naming file, line and key.
#include <gtest/gtest.h>
#include <sys/types.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <tbb/global_control.h>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "support/closed_surfaces.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace fracture::app {
namespace {

fs::path scratch() { return fracture::test::scratchFolder("regions_test"); }

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

const char* kMaterials = R"(name: regions
duration: 0.001
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.25, density: 1000, toughness: 50}
  hard: {youngs_modulus: 2.0e7, poisson_ratio: 0.25, density: 3000, toughness: 500}
  glue: {youngs_modulus: 5.0e5, poisson_ratio: 0.25, density: 800, toughness: 5}
)";

// The name of element e's material.
std::string materialOf(const sim::Body& b, std::size_t e) { return b.materials()[b.mesh.elementMaterial(e)].name; }

sim::Vec3 centroid(const sim::TetMesh& m, std::size_t e) {
  const sim::Tet& t = m.elements[e];
  return 0.25 * (m.material[t[0]] + m.material[t[1]] + m.material[t[2]] + m.material[t[3]]);
}

// A block placed and turned in the world: its x > 0 half is hard (a box region), a ball
// of radius 0.06 about (-0.1, 0, 0) is glue (a sphere region listed first, so it wins
// where both hold), the rest soft. Counted from the world-frame centroids through the
// body's placement, not through the loader's code.
TEST(Regions, EachElementHasTheMaterialOfItsRegion) {
  const fs::path p = write("block.yaml", std::string(kMaterials) + R"(bodies:
  - name: block
    shape: {type: box, size: [0.4, 0.2, 0.2]}
    mesh_size: 0.04
    material: soft
    position: [1, 2, 3]
    orientation: {axis: [0, 0, 1], angle_deg: 90}
    regions:
      - shape: {type: sphere, radius: 0.06, position: [-0.1, 0, 0]}
        material: glue
      - shape: {type: box, size: [0.2, 0.2, 0.2], position: [0.1, 0, 0]}
        material: hard
)");
  const Scene scene = loadScene(p.string());
  ASSERT_EQ(scene.bodies[0].regions.size(), 2u);
  const BuiltWorld built = buildWorld(scene);
  const sim::Body& b = built.world.bodies[0];
  ASSERT_EQ(b.regionMaterials.size(), 2u);
  ASSERT_EQ(b.mesh.materialIndex.size(), b.mesh.elementCount());
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(M_PI / 2, sim::Vec3::UnitZ()));
  int count[3] = {0, 0, 0};  // soft, hard, glue
  for (std::size_t e = 0; e < b.mesh.elementCount(); ++e) {
    const sim::Vec3 c = turn.inverse() * (centroid(b.mesh, e) - sim::Vec3(1, 2, 3));  // body frame
    const std::string want = (c - sim::Vec3(-0.1, 0, 0)).norm() <= 0.06 ? "glue" : c.x() >= 0 ? "hard" : "soft";
    EXPECT_EQ(materialOf(b, e), want) << "element " << e << " at " << c.transpose();
    ++count[want == "soft" ? 0 : want == "hard" ? 1 : 2];
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(count[k], 5) << k;
  // Lumped mass with each element's density: the total is sum rho_e V_e.
  double expected = 0;
  for (std::size_t e = 0; e < b.mesh.elementCount(); ++e)
    expected += b.materials()[b.mesh.elementMaterial(e)].density * b.mesh.volume[e];
  EXPECT_NEAR(b.mesh.totalMass(), expected, 1e-12 * expected);
}

// A CSG operand's material: a cylinder fused to a box gives its elements glue.
TEST(Regions, ACsgOperandNamesItsMaterial) {
  const fs::path p = write("csg.yaml", std::string(kMaterials) + R"(bodies:
  - name: post
    shape:
      type: union
      shapes:
        - {type: box, size: [0.3, 0.3, 0.1]}
        - {type: cylinder, radius: 0.08, height: 0.2, position: [0, 0, 0.1], material: glue}
    mesh_size: 0.04
    material: hard
)");
  const BuiltWorld built = buildWorld(loadScene(p.string()));
  const sim::Body& b = built.world.bodies[0];
  int glue = 0;
  for (std::size_t e = 0; e < b.mesh.elementCount(); ++e) {
    const sim::Vec3 c = centroid(b.mesh, e);
    const bool inCylinder = std::abs(c.z() - 0.1) <= 0.1 && c.head<2>().norm() <= 0.08;
    EXPECT_EQ(materialOf(b, e), inCylinder ? "glue" : "hard") << e;
    glue += inCylinder;
    // The mesh conforms to the operands' faces (app/mesh_io/meshing.cpp): a glue element
    // has every node in the cylinder (its nodes lie on or inside the curved face, to
    // gmsh's rounding, 1e-9 m), a hard one none strictly inside it.
    for (int32_t n : b.mesh.elements[e]) {
      const sim::Vec3& x = b.mesh.material[n];
      const bool inside = std::abs(x.z() - 0.1) < 0.1 - 1e-9 && x.head<2>().norm() < 0.08 - 1e-9;
      const bool within = std::abs(x.z() - 0.1) <= 0.1 + 1e-9 && x.head<2>().norm() <= 0.08 + 1e-9;
      if (inCylinder) EXPECT_TRUE(within) << e;
      else EXPECT_FALSE(inside) << e;
    }
  }
  EXPECT_GT(glue, 5);
}

// A surface as an OBJ file (faces 1-based), coordinates times `unit`.
fs::path writeObj(const std::string& name, const test::ClosedSurface& s, double unit) {
  const fs::path p = scratch() / name;
  std::ofstream out(p);
  out.precision(17);
  for (const sim::Vec3& v : s.vertices) out << "v " << unit * v.x() << " " << unit * v.y() << " " << unit * v.z() << "\n";
  for (const auto& t : s.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  return p;
}

// A block placed and turned in the world with a mesh region: an icosphere of 1280
// triangles written in mm (scale 0.001), placed and turned in the body's frame. Each
// element is hard exactly when its centroid is behind every face plane of the
// polyhedron (the analytic inside of a convex shape, not the loader's winding number),
// counted from the world-frame centroids through both placements.
const char* kMeshRegionBody = R"(bodies:
  - name: block
    shape: {type: box, size: [0.4, 0.2, 0.2]}
    mesh_size: 0.03
    material: soft
    position: [1, 2, 3]
    orientation: {axis: [0, 0, 1], angle_deg: 90}
    regions:
      - shape: {type: mesh, path: ball.obj, scale: 0.001, position: [0.05, 0.01, 0],
                orientation: {axis: [1, 1, 0], angle_deg: 30}}
        material: hard
)";

TEST(Regions, AMeshRegionGivesItsMaterialToTheElementsWhoseCentroidIsInside) {
  const test::ClosedSurface ball = test::icosphere(80, 3);  // mm
  writeObj("ball.obj", ball, 1.0);
  const fs::path p = write("mesh_region.yaml", std::string(kMaterials) + kMeshRegionBody);
  const BuiltWorld built = buildWorld(loadScene(p.string()));
  const sim::Body& b = built.world.bodies[0];
  ASSERT_EQ(b.mesh.materialIndex.size(), b.mesh.elementCount());
  const Eigen::Quaterniond body(Eigen::AngleAxisd(M_PI / 2, sim::Vec3::UnitZ()));
  const Eigen::Quaterniond region(Eigen::AngleAxisd(M_PI / 6, sim::Vec3(1, 1, 0).normalized()));
  int hard = 0, checked = 0;
  for (std::size_t e = 0; e < b.mesh.elementCount(); ++e) {
    const sim::Vec3 c = body.inverse() * (centroid(b.mesh, e) - sim::Vec3(1, 2, 3));  // body frame
    const sim::Vec3 q = 1000 * (region.inverse() * (c - sim::Vec3(0.05, 0.01, 0)));  // mesh frame, mm
    double farthest = -INFINITY;  // the largest signed distance to a face plane, mm
    for (const auto& t : ball.triangles) {
      const sim::Vec3 &x = ball.vertices[t[0]], &y = ball.vertices[t[1]], &z = ball.vertices[t[2]];
      farthest = std::max(farthest, (y - x).cross(z - x).normalized().dot(q - x));
    }
    // Within 1e-6 mm of a face plane the reference's own rounding would decide: none are.
    ASSERT_GT(std::abs(farthest), 1e-6) << "element " << e;
    EXPECT_EQ(materialOf(b, e), farthest < 0 ? "hard" : "soft") << "element " << e << " at " << c.transpose();
    hard += farthest < 0;
    ++checked;
  }
  // The ball (about 2.1e-3 m^3 of the block's 1.6e-2) holds a good share of the elements.
  EXPECT_GT(hard, 100);
  EXPECT_LT(hard, int(b.mesh.elementCount()) / 2);
  std::printf("mesh region: %d of %d elements hard\n", hard, checked);
}

// The elements are tested in parallel: the same materials on 1 and 2 threads.
TEST(Regions, AMeshRegionGivesTheSameBitsOnOneAndTwoThreads) {
  writeObj("ball.obj", test::icosphere(80, 3), 1.0);
  const fs::path p = write("mesh_region_threads.yaml", std::string(kMaterials) + kMeshRegionBody);
  const Scene scene = loadScene(p.string());
  std::vector<uint8_t> index[2];
  for (int threads = 1; threads <= 2; ++threads) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    index[threads - 1] = buildWorld(scene).world.bodies[0].mesh.materialIndex;
  }
  ASSERT_FALSE(index[0].empty());
  EXPECT_EQ(index[0], index[1]);
}

// No regions: one material, and no per-element indices (the paper's body, same bits).
TEST(Regions, ABodyWithoutRegionsHasOneMaterial) {
  const fs::path p = write("plain.yaml", std::string(kMaterials) + R"(bodies:
  - shape: {type: box, size: [0.2, 0.2, 0.2]}
    mesh_size: 0.05
    material: soft
)");
  const BuiltWorld built = buildWorld(loadScene(p.string()));
  EXPECT_TRUE(built.world.bodies[0].regionMaterials.empty());
  EXPECT_TRUE(built.world.bodies[0].mesh.materialIndex.empty());
}

// `mesher: structured`: a region box on the cube grid has element faces on its whole
// boundary. Every element is wholly inside the region (all four nodes) or wholly
// outside its interior (no node strictly inside), and each side has whole cubes of
// six elements (the region is 2 x 2 x 4 cubes of 0.05 m).
TEST(Regions, AStructuredMeshHasElementFacesOnAGridAlignedRegion) {
  const fs::path p = write("grid.yaml", std::string(kMaterials) + R"(bodies:
  - name: block
    shape: {type: box, size: [0.4, 0.2, 0.2]}
    mesh_size: 0.05
    mesher: structured
    material: soft
    regions:
      - {shape: {type: box, size: [0.1, 0.1, 0.2], position: [0.05, -0.05, 0]}, material: hard}
)");
  const BuiltWorld built = buildWorld(loadScene(p.string()));
  const sim::Body& b = built.world.bodies[0];
  ASSERT_EQ(b.mesh.elementCount(), 8u * 4 * 4 * 6);
  const double eps = 1e-12;  // positions are sums of multiples of 0.05: exact to rounding
  const auto inside = [&](const sim::Vec3& x, double margin) {
    return x.x() >= 0 - margin && x.x() <= 0.1 + margin && x.y() >= -0.1 - margin && x.y() <= 0 + margin &&
           x.z() >= -0.1 - margin && x.z() <= 0.1 + margin;
  };
  int hard = 0;
  for (std::size_t e = 0; e < b.mesh.elementCount(); ++e) {
    const bool isHard = materialOf(b, e) == "hard";
    hard += isHard;
    for (int c = 0; c < 4; ++c) {
      const sim::Vec3 x = b.mesh.material[b.mesh.elements[e][c]];
      if (isHard)
        EXPECT_TRUE(inside(x, eps)) << "element " << e << " node at " << x.transpose();
      else
        EXPECT_FALSE(inside(x, -eps)) << "element " << e << " node at " << x.transpose();
    }
  }
  EXPECT_EQ(hard, 2 * 2 * 4 * 6);
  // Only boxes can be meshed so; an unknown mesher is named.
  const std::string sphere = std::string(kMaterials) +
                             "bodies:\n  - shape: {type: sphere, radius: 0.1}\n    mesh_size: 0.05\n"
                             "    mesher: structured\n    material: soft\n";
  test::CommandResult r = test::runFracture("check " + write("bad_mesher.yaml", sphere).string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bodies[0].mesher structured meshes only a box shape"), std::string::npos) << r.output;
  std::string other = sphere;
  other.replace(other.find("structured"), 10, "tetgen");
  r = test::runFracture("check " + write("bad_mesher2.yaml", other).string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bodies[0].mesher must be gmsh"), std::string::npos) << r.output;
}

TEST(Regions, BadRegionsExitTwoNamingFileLineAndKey) {
  const std::string head = std::string(kMaterials) + "bodies:\n  - shape: {type: box, size: [0.2, 0.2, 0.2]}\n"
                                                     "    mesh_size: 0.05\n    material: soft\n";
  struct Case {
    const char* name;
    std::string tail;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"unknown", "    regions:\n      - {shape: {type: box, size: [1, 1, 1]}, material: steel}\n",
       ":12:57: bodies[0].regions[0].material names no material under materials: 'steel'"},
      {"no_shape", "    regions:\n      - {material: hard}\n", ":12:9: bodies[0].regions[0].shape is required"},
      {"bowl", "    regions:\n      - {shape: {type: bowl, radius: 1, thickness: 0.1}, material: hard}\n",
       "bodies[0].regions[0].shape must be a box, sphere, cylinder or mesh (a closed .stl or .obj surface)"},
      {"missing_mesh", "    regions:\n      - {shape: {type: mesh, path: nowhere.stl}, material: hard}\n",
       ":12:36: bodies[0].regions[0].shape.path names a file that does not exist"},
      {"no_material", "    regions:\n      - {shape: {type: sphere, radius: 1}}\n",
       "missing required key bodies[0].regions[0].material"},
  };
  for (const Case& c : cases) {
    const fs::path p = write(std::string("bad_") + c.name + ".yaml", head + c.tail);
    const test::CommandResult r = test::runFracture("check " + p.string());
    EXPECT_EQ(r.exitCode, 2) << c.name << ": " << r.output;
    // The expected text starting with ':' follows the file name (file:line:column: key ...).
    const std::string want = c.expected[0] == ':' ? p.filename().string() + c.expected : c.expected;
    EXPECT_NE(r.output.find(want), std::string::npos) << c.name << ": " << r.output;
  }
  // A CSG operand naming an unknown material, and a material on the body's own shape.
  const std::string operand = std::string(kMaterials) + R"(bodies:
  - shape:
      type: union
      shapes:
        - {type: box, size: [0.2, 0.2, 0.2]}
        - {type: sphere, radius: 0.1, material: steel}
    mesh_size: 0.05
    material: soft
)";
  test::CommandResult r = test::runFracture("check " + write("bad_operand.yaml", operand).string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bodies[0].shape.shapes[1].material names no material under materials: 'steel'"),
            std::string::npos)
      << r.output;
  const std::string top = std::string(kMaterials) +
                          "bodies:\n  - shape: {type: box, size: [0.2, 0.2, 0.2], material: hard}\n"
                          "    mesh_size: 0.05\n    material: soft\n";
  r = test::runFracture("check " + write("bad_top.yaml", top).string());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("bodies[0].shape.material belongs on the body or the region"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fracture::app
