// --check-mesh (app/run/mesh_check.hpp): a broken invariant stops the run as unstable
// (exit 3) with a message naming body, frame and invariant, never as an internal error.
#include "app/run/mesh_check.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim/error.hpp"
#include "support/box_mesh.hpp"

namespace {

using namespace fracture;

sim::World barWorld() {
  sim::World world;
  sim::Body body;
  body.name = "bar";
  body.material = test::testMaterial();
  body.mesh = test::boxMesh(4, 1, 1, sim::Vec3(0.4, 0.1, 0.1), body.material);
  world.bodies.push_back(std::move(body));
  return world;
}

TEST(MeshCheck, AnIntactMeshPasses) {
  const sim::World world = barWorld();
  const app::MeshCheck check(world);
  EXPECT_NO_THROW(check.check(world, 0));
}

TEST(MeshCheck, ABrokenInvariantIsAnUnstableRunNamingBodyAndFrame) {
  sim::World world = barWorld();
  const app::MeshCheck check(world);
  world.bodies[0].mesh.mass[0] *= 2;  // mass no longer conserved (nor eq. 25's lumping)
  try {
    check.check(world, 7);
    FAIL() << "a doubled nodal mass passed the mesh check";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Unstable);
    EXPECT_EQ(e.exitCode(), 3);
    const std::string m = e.what();
    EXPECT_NE(m.find("body 'bar'"), std::string::npos) << m;
    EXPECT_NE(m.find("frame 7"), std::string::npos) << m;
    EXPECT_NE(m.find("mass"), std::string::npos) << m;
  }
}

}  // namespace
