// scenes/brick_wall.yaml: bricks in a weaker mortar struck by a ball; the cracks should
// run along the mortar. The whole scene is a measurement, not a check (disabled: it
// takes 30 minutes): the share of fracture-face area whose element is mortar, for the
// scene header. Run: test_end_to_end --gtest_also_run_disabled_tests --gtest_filter='BrickWall.*'.
// What the suite checks: BrickWall.SmallWallPulledApartCracksAlongItsMortar below (a
// wall of a few bricks, under a second), and tests/sim/material_per_element_test.cpp (a
// bar of a weak and a strong half cracks only on the weak side).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/fragments.hpp"
#include "sim/surface.hpp"
#include "support/scratch_folder.hpp"

namespace fracture::app {
namespace {

struct CrackShare {
  double mortar = 0, joints = 0, total = 0;  // m^2 of fracture faces (rest shape)
  double nearJoints = 0;                     // ... not deeper than `near` inside a brick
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

CrackShare crackAreaInMortar(const sim::Body& b, const BodySpec& spec, double near = 0) {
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
    if (!insideABrick(spec, body, near)) s.nearJoints += area;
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
// mortar's strength. No ground, no gravity and no ball: the wall's left end is clamped
// and its right end pulled along the wall (as tests/sim/fracture_test.cpp's
// PulledBar), slowly enough that the wall is stretched nearly statically. The clamped
// end columns are brick (end pads): with mortar joints at the clamps, the clamps'
// stress concentration broke the wall there. 1,056 elements; about 0.4 s for both runs.
// The step counts fragment contact everywhere (contact_bound: everywhere), as when the
// shares below were measured: in reach (the default since 2026-12-25) nothing touches
// and the step is 2.7x as long (140 steps against 380), and the wall with bricks as weak
// as the mortar then put 26.5% of its crack on mortar elements against 17.8% (the wall
// with strong bricks 44.2% against 44.6%, 89.4% within half an element of the joints).
const char* kSmallWall = R"(name: small_wall
duration: 0.01
integrator: {method: imex, time_step: auto, contact_bound: everywhere}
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
    fixed:
      - box: {min: [-1, -1, -1], max: [0.001, 1, 1]}
      - box: {min: [0.799, -1, -1], max: [2, 1, 1]}
    regions:
      - {shape: {type: box, size: [0.05, 0.2, 0.6], position: [-0.375, 0, 0]}, material: brick}   # end pads
      - {shape: {type: box, size: [0.05, 0.2, 0.6], position: [0.375, 0, 0]}, material: brick}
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

struct PulledWall {
  CrackShare share;
  double mortarVolume = 0;  // share of the wall's
  int steps = 0;
  double time = 0;
  std::size_t pieces = 1;
};

// Pulls the small wall with bricks of strength `brickStrength` (Pa, as YAML text) until
// it has come apart (two fragments) or 20 ms have passed.
PulledWall pullSmallWall(const std::string& brickStrength) {
  const std::filesystem::path dir = test::scratchFolder("brick_wall_test");
  std::string text = kSmallWall;
  text.replace(text.find("1.0e6"), 5, brickStrength);
  std::ofstream(dir / "small_wall.yaml") << text;
  const Scene scene = loadScene((dir / "small_wall.yaml").string());
  BuiltWorld built = buildWorld(scene);
  sim::World& world = built.world;
  world.monitor.runawayFactor = 1e30;  // the driven end pumps energy in on purpose
  sim::Body& wall = world.bodies[0];
  PulledWall out;
  for (std::size_t e = 0; e < wall.mesh.elementCount(); ++e)
    if (wall.mesh.elementMaterial(e) == 0) out.mortarVolume += wall.mesh.volume[e];
  out.mortarVolume /= wall.mesh.totalVolume();
  // 0.05 m/s: the stress wave the driven end sends in, rho c v = 1700 x 343 x 0.05 =
  // 2.9e4 Pa, is under a third of the mortar's strength (at 0.5 m/s it broke the end
  // joint at once), and a wave crosses the wall (0.8 m at 343 m/s in the mortar, 2.3 ms)
  // while the strain grows by 1.5e-4, a third of the mortar's failure strain
  // (1e5 / 2e8 = 5e-4): the wall is stretched nearly statically.
  const double speed = 0.05;
  while (world.time < 0.02 && out.pieces < 2) {
    sim::TetMesh& mesh = wall.mesh;
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      if (mesh.fixed[n] && mesh.material[n].x() > 0.4) {
        mesh.world[n].x() += world.timeStep() * speed;
        mesh.velocity[n] = sim::Vec3(speed, 0, 0);
      }
    world.step();
    if (++out.steps % 20 == 0) out.pieces = sim::fragments(mesh).size();
  }
  out.time = world.time;
  // Half an element (0.025 m): a crack through a node on a brick face is a plane through
  // that node, so where it leaves the face it cuts the bricks' elements next to it,
  // within their first element.
  out.share = crackAreaInMortar(wall, scene.bodies[0], 0.025);
  std::printf("small wall, brick strength %s Pa: %d steps to t = %.3g ms, %zu pieces, mortar %.3f of the volume; "
              "%d crack faces, %.4f m^2: %.3f on mortar elements, %.3f along the joints, %.3f within half an "
              "element of them\n",
              brickStrength.c_str(), out.steps, 1e3 * out.time, out.pieces, out.mortarVolume, out.share.faces,
              out.share.total, out.share.mortar / out.share.total, out.share.joints / out.share.total,
              out.share.nearJoints / out.share.total);
  return out;
}

TEST(BrickWall, SmallWallPulledApartCracksAlongItsMortar) {
  const PulledWall weak = pullSmallWall("1.0e6");
  ASSERT_GT(weak.share.faces, 0) << "nothing broke";
  EXPECT_GE(weak.pieces, 2u) << "still whole at t = " << weak.time;
  // The same wall with the bricks as weak as the mortar: where its crack runs says how
  // much crack area the joints get from the geometry, the stiffnesses and the load alone.
  const PulledWall even = pullSmallWall("1.0e5");
  ASSERT_GT(even.share.faces, 0) << "nothing broke";
  // Measured (2026-12-23): 90.4% of the crack area within half an element of the
  // joints (72.8% strictly on them: the crack steps along head and bed joints, and
  // where it turns from one into the other it cuts the brick's corner along the grid
  // cubes' diagonal faces, one element deep), 44.6% on mortar elements; with bricks as
  // weak as the mortar 17.8% on mortar elements (73.3% within half an element). Mortar
  // is 33% of the volume.
  // Mostly along the mortar: 0.85, since only those corner cuts, an element deep at
  // each turn of the crack, may leave the joints.
  EXPECT_GT(weak.share.nearJoints / weak.share.total, 0.85);
  // And because the mortar is weaker, not because of the geometry or the stiffnesses:
  // over twice the share on mortar elements of the wall whose bricks are as weak.
  EXPECT_GT(weak.share.mortar / weak.share.total, 2 * even.share.mortar / even.share.total);
}

}  // namespace
}  // namespace fracture::app
