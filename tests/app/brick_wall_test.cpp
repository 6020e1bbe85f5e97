// scenes/brick_wall.yaml: bricks in a weaker mortar struck by a ball; the cracks should
// run along the mortar. A measurement, not a check (disabled: the whole scene takes
// minutes): the share of fracture-face area whose element is mortar, for the scene
// header. Run: test_app --gtest_also_run_disabled_tests --gtest_filter='BrickWall.*'.
// (What the suite checks of it: tests/sim/multi_material_test.cpp, a bar of a weak and a
// strong half cracks only on the weak side.)
#include <gtest/gtest.h>

#include <iostream>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/surface.hpp"

namespace fracture::app {
namespace {

struct CrackShare {
  double mortar = 0, total = 0;  // m^2 of fracture faces (rest shape)
  int faces = 0;
};

CrackShare crackAreaInMortar(const sim::Body& b) {
  CrackShare s;
  for (const sim::BoundaryFace& f : sim::boundaryFaces(b.mesh)) {
    if (!f.fracture) continue;
    const auto& u = b.mesh.material;
    const double area = 0.5 * (u[f.nodes[1]] - u[f.nodes[0]]).cross(u[f.nodes[2]] - u[f.nodes[0]]).norm();
    s.total += area;
    ++s.faces;
    if (b.materials()[b.mesh.elementMaterial(std::size_t(f.element))].name == "mortar") s.mortar += area;
  }
  return s;
}

TEST(BrickWall, DISABLED_MeasureTheWholeScene) {
  const Scene scene = loadScene(FRACTURE_SOURCE_DIR "/scenes/brick_wall.yaml");
  BuiltWorld built = buildWorld(scene);
  const sim::Body& wall = built.world.bodies[0];
  double mortarVolume = 0;
  for (std::size_t e = 0; e < wall.mesh.elementCount(); ++e)
    if (wall.mesh.elementMaterial(e) == 0) mortarVolume += wall.mesh.volume[e];
  built.world.advanceTo(scene.duration);
  const CrackShare s = crackAreaInMortar(wall);
  ASSERT_GT(s.faces, 0) << "nothing broke";
  std::cout << "mortar " << mortarVolume / wall.mesh.totalVolume() << " of the volume; crack faces " << s.faces
            << ", area " << s.total << " m^2, mortar share of it " << s.mortar / s.total << "\n";
}

}  // namespace
}  // namespace fracture::app
