// scenes/brick_wall.yaml: bricks in a weaker mortar struck by a ball; the cracks should
// run along the mortar. The whole scene is a measurement, not a check (disabled: it
// takes 30 minutes): the share of fracture-face area whose element is mortar, for the
// scene header. Run: test_app --gtest_also_run_disabled_tests --gtest_filter='BrickWall.*'.
// What the suite checks: BrickWall.SmallWallPulledApartCracksAlongItsMortar below (a
// wall of a few bricks, seconds), and tests/sim/multi_material_test.cpp (a bar of a weak
// and a strong half cracks only on the weak side).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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

// Three courses of bricks (0.15 m cubes of 3 x 3 grid cells, one cell thick) in running
// bond, in mortar joints one 0.05 m cell wide, on the structured grid (so every brick
// face is made of element faces): brick_wall.yaml's materials, bricks ten times the
// mortar's strength. No ground and no ball: the wall's halves are set flying apart
// (v = rate (x - centre) along the wall), which loads it in tension along x
// everywhere, most in the middle (tests/support/flying_apart_bar.hpp's loading).
const char* kSmallWall = R"(name: small_wall
duration: 0.01
integrator: {method: imex, time_step: auto}
gravity: [0, 0, 0]
materials:
  brick: {youngs_modulus: 6.0e8, poisson_ratio: 0.2, phi: 8300, psi: 12500, density: 1900, strength: 1.0e6}
  mortar: {youngs_modulus: 2.0e8, poisson_ratio: 0.2, phi: 2800, psi: 4200, density: 1700, strength: 1.0e5}
fracture: {snap_distance: 0.02, snap_angle: 0.3, min_volume_fraction: 0.3}
bodies:
  - name: wall
    shape: {type: box, size: [0.8, 0.05, 0.55]}
    mesh_size: 0.05
    mesher: structured
    material: mortar
    position: [0.4, 0, 0.275]
    regions:
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.325, 0, -0.2]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.125, 0, -0.2]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.075, 0, -0.2]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.275, 0, -0.2]}, material: brick}
      - {shape: {type: box, size: [0.05, 0.2, 0.15], position: [-0.375, 0, 0.0]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.225, 0, 0.0]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.025, 0, 0.0]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.175, 0, 0.0]}, material: brick}
      - {shape: {type: box, size: [0.10, 0.2, 0.15], position: [0.35, 0, 0.0]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.325, 0, 0.2]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [-0.125, 0, 0.2]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.075, 0, 0.2]}, material: brick}
      - {shape: {type: box, size: [0.15, 0.2, 0.15], position: [0.275, 0, 0.2]}, material: brick}
)";

TEST(BrickWall, SmallWallPulledApartCracksAlongItsMortar) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("fracture_brick_wall_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "small_wall.yaml") << kSmallWall;
  const Scene scene = loadScene((dir / "small_wall.yaml").string());
  BuiltWorld built = buildWorld(scene);
  sim::Body& wall = built.world.bodies[0];
  double mortarVolume = 0;
  for (std::size_t e = 0; e < wall.mesh.elementCount(); ++e)
    if (wall.mesh.elementMaterial(e) == 0) mortarVolume += wall.mesh.volume[e];
  // 1/s: the strain reaches the mortar's failure strain (1e5 / 2e8 = 5e-4) at 0.1 ms,
  // long before the free ends' unloading waves reach the middle (0.4 m at about 350 m/s
  // in the mortar, over 1 ms).
  const double rate = 5.0;
  for (std::size_t n = 0; n < wall.mesh.nodeCount(); ++n)
    wall.mesh.velocity[n] = sim::Vec3(rate * (wall.mesh.material[n].x() - 0.4), 0, 0);
  built.world.advanceTo(0.004);
  const CrackShare s = crackAreaInMortar(wall, scene.bodies[0]);
  const double mortarShare = mortarVolume / wall.mesh.totalVolume();
  std::printf("small wall: %zu elements, mortar %.3f of the volume; %d crack faces, %.4f m^2, %.3f on mortar elements, "
              "%.3f along the joints\n",
              wall.mesh.elementCount(), mortarShare, s.faces, s.total, s.mortar / s.total, s.joints / s.total);
  ASSERT_GT(s.faces, 0) << "nothing broke";
  EXPECT_GT(s.joints / s.total, 0.9);
}

}  // namespace
}  // namespace fracture::app
