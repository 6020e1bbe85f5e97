// A mesh region's surface file (app/mesh_io/region_surfaces.hpp): one that is open (an
// edge with a triangle on one side only), inside out, or a tetrahedral mesh is refused by
// `fracture check` with exit 2, naming the scene file, line and key, then the surface
// file and what is wrong with it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/mesh_io/region_surfaces.hpp"
#include "app/scene/scene.hpp"
#include "support/closed_surfaces.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace fracture::app {
namespace {

fs::path scratch() { return fracture::test::scratchFolder("region_surfaces_test"); }

fs::path writeText(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p;
}

void writeObj(const std::string& name, const test::ClosedSurface& s) {
  std::ofstream out(scratch() / name);
  for (const sim::Vec3& v : s.vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& t : s.triangles) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

// The region's shape is on line 11 of this scene, its mapping at column 16.
std::string sceneWithRegion(const std::string& file) {
  return R"(name: mesh_region
duration: 0.001
materials:
  soft: {youngs_modulus: 1.0e6, poisson_ratio: 0.25, density: 1000, toughness: 50}
  hard: {youngs_modulus: 2.0e7, poisson_ratio: 0.25, density: 3000, toughness: 500}
bodies:
  - shape: {type: box, size: [0.4, 0.4, 0.4]}
    mesh_size: 0.1
    material: soft
    regions:
      - shape: {type: mesh, path: )" + file + R"(, scale: 0.1}
        material: hard
)";
}

TEST(RegionSurfaces, AClosedSurfaceGivesAnInsideTestAndOtherRegionsNone) {
  writeObj("good.obj", test::gridCube(1, 2));  // the cube [-0.1, 0.1]^3 after the scale
  const Scene scene = loadScene(writeText("good.yaml", sceneWithRegion("good.obj")).string());
  const auto surfaces = regionSurfaces(scene.bodies[0]);
  ASSERT_EQ(surfaces.size(), 1u);
  ASSERT_NE(surfaces[0], nullptr);
  EXPECT_TRUE(surfaces[0]->contains(sim::Vec3(0.09, -0.09, 0.05)));
  EXPECT_FALSE(surfaces[0]->contains(sim::Vec3(0.11, 0, 0)));  // outside only after the scale
  BodySpec plain = scene.bodies[0];
  plain.regions[0].shape.type = Shape::Type::Box;
  EXPECT_TRUE(regionSurfaces(plain).empty());
}

TEST(RegionSurfaces, AnOpenInsideOutOrTetrahedralMeshExitsTwoNamingFileLineAndKey) {
  test::ClosedSurface open = test::gridCube(1, 2);
  open.triangles.pop_back();  // a hole: two edges with a triangle on one side only
  writeObj("open.obj", open);
  test::ClosedSurface inverted = test::gridCube(1, 2);
  for (auto& t : inverted.triangles) std::swap(t[1], t[2]);
  writeObj("inverted.obj", inverted);
  writeText("solid.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  struct Case {
    const char* file;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"open.obj", ":11:16: bodies[0].regions[0].shape.path must name a closed, outward-facing triangle surface: "},
      {"inverted.obj", ":11:16: bodies[0].regions[0].shape.path must name a closed, outward-facing triangle surface: "},
      {"solid.msh", "bodies[0].regions[0].shape is a tetrahedral mesh file; a mesh region must be a closed triangle "
                    "surface (.stl or .obj)"},
  };
  const std::vector<std::string> because = {
      "open.obj: the surface is not closed and consistently oriented: the edge from",
      "inverted.obj: the surface is inside out",
      "",
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path scene = writeText("bad_" + std::to_string(k) + ".yaml", sceneWithRegion(cases[k].file));
    const test::CommandResult r = test::runFracture("check " + scene.string());
    EXPECT_EQ(r.exitCode, 2) << cases[k].file << ": " << r.output;
    const std::string want = cases[k].expected[0] == ':' ? scene.filename().string() + cases[k].expected : cases[k].expected;
    EXPECT_NE(r.output.find(want), std::string::npos) << cases[k].file << ": " << r.output;
    EXPECT_NE(r.output.find(because[k]), std::string::npos) << cases[k].file << ": " << r.output;
  }
}

}  // namespace
}  // namespace fracture::app
