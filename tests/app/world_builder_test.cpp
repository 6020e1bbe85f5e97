// app/run/world_builder: integrator.method auto, the default, resolved when the world is
// built (sim/integrator_choice.hpp). A scene that names no method runs bit for bit as
// the same scene naming the method auto chose.
#include <gtest/gtest.h>

#include <string>

#include "app/run/checkpoint.hpp"
#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"

using namespace fracture;

namespace {

// A 4 cm clay cube at mesh_size 5 mm, falling; `viscosity` and `method` are YAML text.
std::string scene(const std::string& viscosity, const std::string& method) {
  return "duration: 0.001\n" + (method.empty() ? std::string() : "integrator: {method: " + method + "}\n") +
         "gravity: [0, 0, -9.81]\n"
         "materials:\n  clay: {lambda: 2.65e6, mu: 3.97e6, " + viscosity + "density: 1013}\n"
         "bodies:\n  - {name: cube, shape: {type: box, size: [0.04, 0.04, 0.04]}, mesh_size: 0.005, material: clay}\n";
}

std::string hashAfterSteps(app::BuiltWorld& built, int steps) {
  for (int i = 0; i < steps; ++i) built.world.step();
  return app::hex(app::stateHash(built.world));
}

}  // namespace

TEST(WorldBuilder, AutoIntegratorRunsAsTheMethodItChose) {
  struct Case {
    std::string viscosity, named;
    sim::Integrator expected;
  };
  const Case cases[] = {
      {"phi: 264, psi: 397, ", "imex", sim::Integrator::Imex},                      // Table 1's clay
      {"phi: 2.64, psi: 3.97, ", "symplectic_euler", sim::Integrator::SymplecticEuler},  // a hundredth of it
      {"", "symplectic_euler", sim::Integrator::SymplecticEuler},                   // none
  };
  for (const Case& c : cases) {
    app::BuiltWorld automatic = app::buildWorld(app::parseScene(scene(c.viscosity, ""), "auto.yaml"));
    ASSERT_TRUE(automatic.integratorChoice.has_value()) << c.viscosity;
    EXPECT_EQ(automatic.world.integrator, c.expected) << c.viscosity;
    EXPECT_EQ(automatic.integratorChoice->integrator, c.expected) << c.viscosity;
    app::BuiltWorld named = app::buildWorld(app::parseScene(scene(c.viscosity, c.named), "named.yaml"));
    EXPECT_FALSE(named.integratorChoice.has_value());
    EXPECT_EQ(automatic.world.timeStep(), named.world.timeStep()) << c.viscosity;
    EXPECT_EQ(hashAfterSteps(automatic, 30), hashAfterSteps(named, 30)) << c.viscosity;
  }
}

TEST(WorldBuilder, AutoIsAlsoAValueAndUnknownMethodsNameIt) {
  const app::Scene s = app::parseScene(scene("", "auto"), "auto.yaml");
  EXPECT_FALSE(s.integrator.has_value());
  try {
    app::parseScene(scene("", "leapfrog"), "bad.yaml");
    FAIL() << "leapfrog was accepted";
  } catch (const std::exception& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:2"), std::string::npos) << m;
    EXPECT_NE(m.find("must be auto, symplectic_euler"), std::string::npos) << m;
  }
}
