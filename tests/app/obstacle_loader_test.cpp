// The scene's obstacles list and contact section (app/scene/obstacle_loader.hpp): every key
// lands in the typed spec, and mistakes are reported with file:line:column, the key,
// what was expected and what was found.
#include "app/scene/obstacle_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scene/scene.hpp"
#include "app/run/world_builder.hpp"
#include "sim/error.hpp"

namespace fs = std::filesystem;
using namespace fracture;

namespace {

const char* kHead = R"(name: obstacles
duration: 0.01
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
)";

std::string writeScene(const std::string& name, const std::string& tail) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_obstacles_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / (name + ".yaml");
  std::ofstream(p) << kHead << tail;
  return p.string();
}

std::string errorOf(const std::string& name, const std::string& tail) {
  const std::string path = writeScene(name, tail);
  try {
    app::loadScene(path);
  } catch (const fracture::Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(ObstacleLoader, ReadsEveryObstacleKindAndTheContactSection) {
  const app::Scene s = app::loadScene(writeScene("all", R"(obstacles:
  - type: plane
    normal: [0, 0, 2]
    point: [0, 0, -1]
    stiffness: 1.0e7
    damping: 0.3
    friction: 0.4
    restitution: 0.25
    rolling_resistance: 0.02
  - type: box
    name: table
    size: [1, 2, 0.5]
    position: [0, 0, -0.25]
    restitution: 0.6
  - type: sphere
    name: ball
    radius: 0.1
    motion: dynamic
    density: 1000
    position: [0, 0, 1]
    velocity: [1, 0, 0]
    rolling_resistance: 0.3
    method: overlap_volume
  - type: sphere
    name: wrecker
    radius: 0.2
    motion: pendulum
    pivot: [0, 0, 3]
    length: 2
    angle_deg: 30
contact:
  friction: 0.2
  margin: 0.001
  self: always
  method: node_penetration
  law: paper
)"));
  ASSERT_EQ(s.obstacles.size(), 4u);
  const auto& plane = s.obstacles[0];
  EXPECT_EQ(plane.type, app::ObstacleSpec::Type::Plane);
  EXPECT_EQ(plane.ground.offset, -1.0);  // n.point with n normalized: exact
  EXPECT_EQ(plane.ground.friction, 0.4);
  EXPECT_EQ(plane.ground.damping, 0.3);
  EXPECT_EQ(plane.ground.restitution, 0.25);
  EXPECT_EQ(plane.ground.rollingResistance, 0.02);
  const auto& box = s.obstacles[1];
  EXPECT_EQ(box.type, app::ObstacleSpec::Type::Box);
  EXPECT_EQ(box.rigid.shape.halfExtents, sim::Vec3(0.5, 1, 0.25));
  EXPECT_EQ(box.rigid.motion.type, collide::RigidMotion::Type::Static);
  EXPECT_EQ(box.rigid.restitution, 0.6);
  const auto& ball = s.obstacles[2];
  // mass = density x 4/3 pi r^3 = 4.18879 kg (1e-12 relative: one product)
  EXPECT_NEAR(ball.rigid.motion.mass, 1000 * 4.0 / 3.0 * M_PI * 1e-3, 1e-12 * 4.2);
  EXPECT_EQ(ball.rigid.motion.initial.velocity, sim::Vec3(1, 0, 0));
  EXPECT_EQ(ball.rigid.restitution, 0.3);  // the default, as the plane's
  EXPECT_EQ(ball.rigid.rollingResistance, 0.3);
  EXPECT_EQ(box.rigid.rollingResistance, 0.0);  // the default: off
  const auto& wrecker = s.obstacles[3];
  EXPECT_EQ(ball.rigid.sphereMethod, collide::RigidObstacleSettings::SphereMethod::OverlapVolume);
  EXPECT_EQ(wrecker.rigid.sphereMethod, collide::RigidObstacleSettings::SphereMethod::Nodes);  // the default
  EXPECT_EQ(wrecker.rigid.motion.type, collide::RigidMotion::Type::Pendulum);
  EXPECT_NEAR(wrecker.rigid.motion.angle, M_PI / 6, 1e-15);  // one multiplication of rounding
  EXPECT_EQ(wrecker.rigid.gravity, s.gravity);
  EXPECT_EQ(s.contact.settings.friction, 0.2);
  EXPECT_EQ(s.contact.settings.margin, 0.001);
  EXPECT_EQ(s.contact.settings.self, collide::TetContactSettings::Self::All);
  EXPECT_EQ(s.contact.settings.method, collide::TetContactSettings::Method::NodePenetration);
  EXPECT_EQ(s.contact.settings.law, collide::ContactLaw::Paper);
}

TEST(ObstacleLoader, ErrorsNameThePlaceTheKeyAndWhatWasFound) {
  struct Case {
    const char* name;
    const char* tail;
    const char* expected;
  } cases[] = {
      {"unknown_type", "obstacles:\n  - type: cone\n", ":10:11: obstacles[0].type must be plane, box, sphere or mesh, got 'cone'"},
      {"static_velocity", "obstacles:\n  - type: sphere\n    radius: 0.1\n    position: [0, 0, 1]\n    velocity: [0, 0, 1]\n",
       ":13:5: unknown key obstacles[0].velocity; expected one of:"},
      {"pendulum_position",
       "obstacles:\n  - type: sphere\n    radius: 0.1\n    motion: pendulum\n    position: [0, 0, 1]\n",
       ":13:15: obstacles[0].position is set by pivot, length and angle"},
      {"mass_and_density",
       "obstacles:\n  - type: box\n    size: [1, 1, 1]\n    motion: dynamic\n    position: [0, 0, 0]\n"
       "    mass: 1\n    density: 2\n",
       "obstacles[0].density a dynamic obstacle needs exactly one of mass (kg) or density (kg/m^3)"},
      {"bad_motion", "obstacles:\n  - type: box\n    size: [1, 1, 1]\n    motion: flying\n    position: [0, 0, 0]\n",
       ":12:13: obstacles[0].motion must be static, linear, pendulum or dynamic, got 'flying'"},
      {"negative_radius", "obstacles:\n  - type: sphere\n    radius: -1\n    position: [0, 0, 0]\n",
       ":11:13: obstacles[0].radius must be > 0, got -1"},
      {"bad_restitution", "obstacles:\n  - type: plane\n    restitution: 1.5\n",
       "obstacles[0].restitution must be between 0 and 1 (the share of normal speed a piece keeps"},
      {"bad_box_restitution", "obstacles:\n  - type: box\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n    restitution: -0.1\n",
       ":13:18: obstacles[0].restitution must be between 0 and 1 (the share of normal speed a piece keeps"},
      {"bad_rolling", "obstacles:\n  - type: plane\n    rolling_resistance: -0.1\n",
       "obstacles[0].rolling_resistance must be >= 0, got -0.1"},
      {"bad_ball_rolling",
       "obstacles:\n  - type: sphere\n    radius: 0.1\n    motion: dynamic\n    mass: 1\n    position: [0, 0, 1]\n"
       "    rolling_resistance: -0.2\n",
       ":15:25: obstacles[0].rolling_resistance must be >= 0, got -0.2"},
      {"static_rolling", "obstacles:\n  - type: box\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n    rolling_resistance: 0.1\n",
       "obstacles[0].rolling_resistance applies only to an obstacle with motion: dynamic"},
      {"bad_sphere_method", "obstacles:\n  - type: sphere\n    radius: 0.1\n    position: [0, 0, 1]\n    method: exact\n",
       ":13:13: obstacles[0].method must be nodes (each surface node pushed out) or overlap_volume"},
      {"box_method", "obstacles:\n  - type: box\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n    method: nodes\n",
       ":13:5: unknown key obstacles[0].method"},
      {"bad_self", "contact:\n  self: sometimes\n", ":10:9: contact.self must be auto (bodies that can break), always or never, got 'sometimes'"},
      {"bad_law", "contact:\n  law: hertz\n", ":10:8: contact.law must be potential (energy k V^2 / 2) or paper (force k V), got 'hertz'"},
      {"contact_unknown", "contact:\n  stifness: 3\n", ":10:3: unknown key contact.stifness; expected one of: damping friction law margin method restitution self stiffness"},
  };
  for (const Case& c : cases) {
    const std::string message = errorOf(c.name, c.tail);
    EXPECT_NE(message.find(std::string(c.name) + ".yaml"), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.name << ": " << message;
  }
}

TEST(ObstacleWiring, BroadPhaseOnlyWhenBodiesCanMeet) {
  // Pay for use: one unbreakable body over a plane and beside a rigid ball gets no
  // tet-tet contact; a second body brings it in. The plane is under the box's bottom
  // face: a body starting in the floor is refused (app/run/start_overlap.hpp).
  const std::string obstacles = R"(obstacles:
  - type: plane
    point: [0, 0, -0.05]
  - type: sphere
    radius: 0.05
    position: [1, 0, 0]
)";
  const auto names = [](const sim::World& w) {
    std::vector<std::string> n;
    for (const auto& f : w.externalForces) n.emplace_back(f->name());
    return n;
  };
  const app::BuiltWorld one = app::buildWorld(app::loadScene(writeScene("one", obstacles)));
  EXPECT_EQ(names(one.world), (std::vector<std::string>{"ground", "obstacle1"}));
  // The handles are the world's own parts, in the scene's order.
  ASSERT_EQ(one.parts.grounds.size(), 1u);
  ASSERT_EQ(one.parts.obstacles.size(), 1u);
  EXPECT_EQ(one.parts.grounds[0], one.world.externalForces[0].get());
  EXPECT_EQ(one.parts.obstacles[0], one.world.externalForces[1].get());
  EXPECT_EQ(one.parts.tetContact, nullptr);
  const app::BuiltWorld two = app::buildWorld(app::loadScene(writeScene("two", std::string(R"(  - name: second
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
    position: [0, 0, 0.3]
)") + obstacles)));
  EXPECT_EQ(names(two.world), (std::vector<std::string>{"ground", "obstacle1", "tet_contact"}));
  EXPECT_EQ(two.parts.tetContact, two.world.externalForces[2].get());
}

TEST(ObstacleLoader, ReadsATriangleMeshObstacle) {
  // A unit cube as OBJ (outward faces), scaled by 2 and placed; dynamic is refused.
  const std::string path = writeScene("mesh_dummy", "");
  const fs::path obj = fs::path(path).parent_path() / "cube.obj";
  std::ofstream(obj) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\nv 1 1 1\n"
                        "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\n"
                        "f 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\nf 2 8 6\n";
  const app::Scene s = app::loadScene(writeScene("mesh", R"(obstacles:
  - type: mesh
    path: cube.obj
    scale: 2
    position: [0, 0, -2]
)"));
  ASSERT_EQ(s.obstacles.size(), 1u);
  const auto& o = s.obstacles[0];
  EXPECT_EQ(o.type, app::ObstacleSpec::Type::Mesh);
  EXPECT_EQ(fs::path(o.surfacePath), obj);
  const collide::RigidObstacleSettings rigid = app::rigidObstacleSettings(o, s.gravity);
  ASSERT_TRUE(rigid.shape.surface);
  EXPECT_EQ(rigid.shape.surface->triangles.size(), 12u);
  EXPECT_NEAR(rigid.shape.radius, 2 * std::sqrt(3.0), 1e-12);  // the far corner, scaled
  const std::string message = errorOf("mesh_dynamic", R"(obstacles:
  - type: mesh
    path: cube.obj
    motion: dynamic
    position: [0, 0, 0]
    mass: 1
)");
  EXPECT_NE(message.find(":12:13: obstacles[0].motion dynamic needs a box or a sphere"), std::string::npos) << message;
}
