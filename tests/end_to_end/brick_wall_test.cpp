// scenes/brick_wall.yaml: bricks in a weaker mortar struck by a ball; the cracks should
// run along the mortar. A measurement, not a check (disabled: the whole scene takes
// minutes): the share of fracture-face area whose element is mortar, for the scene
// header. Run: test_end_to_end --gtest_also_run_disabled_tests --gtest_filter='BrickWall.*'.
// (What the suite checks of it: tests/sim/material_per_element_test.cpp, a bar of a weak and a
// strong half cracks only on the weak side.)
#include <gtest/gtest.h>

#include <iostream>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/surface.hpp"

namespace fracture::app {
namespace {

struct CrackShare {
  double mortar = 0, joints = 0, total = 0;  // m^2 of fracture faces (rest shape)
  int faces = 0;
};

// Whether body-frame point p lies inside a brick region by more than `margin`.
bool insideABrick(const BodySpec& spec, const sim::Vec3& p, double margin) {
  for (const MaterialRegion& r : spec.regions) {
    if (r.material != "brick" || r.shape.type != Shape::Type::Box) continue;
    const sim::Vec3 q = r.shape.placement.orientation.inverse() * (p - r.shape.placement.position);
    if (((q.cwiseAbs() - 0.5 * r.shape.size).array() < -margin).all()) return true;
  }
  return false;
}

CrackShare crackAreaInMortar(const sim::Body& b, const BodySpec& spec) {
  CrackShare s;
  for (const sim::BoundaryFace& f : sim::boundaryFaces(b.mesh)) {
    if (!f.fracture) continue;
    const auto& u = b.mesh.material;
    const double area = 0.5 * (u[f.nodes[1]] - u[f.nodes[0]]).cross(u[f.nodes[2]] - u[f.nodes[0]]).norm();
    s.total += area;
    ++s.faces;
    if (b.materials()[b.mesh.elementMaterial(std::size_t(f.element))].name == "mortar") s.mortar += area;
    const sim::Vec3 centroid = (u[f.nodes[0]] + u[f.nodes[1]] + u[f.nodes[2]]) / 3;
    const sim::Vec3 body = spec.placement.orientation.inverse() * (centroid - spec.placement.position);
    if (!insideABrick(spec, body, 1e-6)) s.joints += area;  // 1 um: far above rounding, far below an element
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
  const CrackShare s = crackAreaInMortar(wall, scene.bodies[0]);
  ASSERT_GT(s.faces, 0) << "nothing broke";
  std::cout << "mortar " << mortarVolume / wall.mesh.totalVolume() << " of the volume; crack faces " << s.faces
            << ", area " << s.total << " m^2, mortar share of it " << s.mortar / s.total
            << ", along the joints (not inside a brick) " << s.joints / s.total << "\n";
}

}  // namespace
}  // namespace fracture::app
