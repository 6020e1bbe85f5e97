// Rigid obstacles against each other from a scene file (app/run/world_builder.cpp makes
// collide::ObstacleContact when a dynamic obstacle has something to touch): a dynamic box
// dropped on a static box and a dynamic ball dropped on a mesh obstacle read from an OBJ
// both come to rest on them (before box-box and mesh contact they fell through).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "collide/obstacle_contact.hpp"
#include "collide/rigid_contact.hpp"

namespace fs = std::filesystem;
using namespace fracture;

TEST(ObstaclePairsScene, DynamicBoxAndBallRestOnABoxAndAMeshObstacle) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_obstacle_pairs_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // A unit cube (outward faces) as the mesh obstacle, placed with its top at z = 0.
  std::ofstream(dir / "cube.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                                     "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
                                     "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  std::ofstream(dir / "scene.yaml") << R"(name: pairs
duration: 0.3
frame_rate: 10
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - name: far
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
    position: [-5, 0, 0]
obstacles:
  - type: box
    size: [1, 1, 0.2]
    position: [0, 0, 0]
  - type: box
    size: [0.1, 0.12, 0.08]
    motion: dynamic
    density: 2000
    position: [0.1, 0.05, 0.15]
  - type: mesh
    path: cube.obj
    position: [2, -0.5, -1]
  - type: sphere
    radius: 0.05
    motion: dynamic
    density: 2000
    position: [2.5, 0, 0.06]
)";
  app::BuiltWorld built = app::buildWorld(app::loadScene((dir / "scene.yaml").string()));
  ASSERT_NE(built.parts.obstacleContact, nullptr);
  ASSERT_EQ(built.parts.obstacles.size(), 4u);
  while (built.world.time < 0.3) built.world.step();
  const collide::RigidPose& box = built.parts.obstacles[1]->pose();
  const collide::RigidPose& ball = built.parts.obstacles[3]->pose();
  std::printf("box at z %.6f m (top 0.1 + 0.04), ball at z %.6f m (top 0 + 0.05), step %.2e s\n", box.position.z(),
              ball.position.z(), built.world.timeStep());
  // Resting on top: the sinks are far below 0.1 mm at any step the body allows
  // (docs/contact.md: 2.4e-7 m and 5e-5 m at h = 2e-5 and 1e-5 s, growing as h^2 and h).
  EXPECT_NEAR(box.position.z(), 0.14, 1e-4);
  EXPECT_NEAR(ball.position.z(), 0.05, 1e-3);
  EXPECT_LT(box.velocity.norm(), 1e-3);
  EXPECT_LT(ball.velocity.norm(), 1e-3);
  fs::remove_all(dir);
}
