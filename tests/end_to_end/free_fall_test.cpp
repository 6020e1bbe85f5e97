// A block released above the ground: time of impact against sqrt(2 h / g), and the
// ground's penalty keeps it from sinking through.
#include <gtest/gtest.h>

#include <cmath>

#include "collide/ground_contact.hpp"
#include "sim/world.hpp"
#include "support/box_mesh.hpp"

using namespace fracture;
using sim::Vec3;

TEST(FreeFall, BlockHitsGroundAtSqrtTwoHOverG) {
  const double h = 0.5, g = 9.81;
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.psi = 10;  // damped, as a real block would be
  sim::World w;
  sim::Body b;
  b.material = mat;
  b.mesh = test::boxMesh(3, 3, 3, Vec3(0.1, 0.1, 0.1), mat, Vec3(0, 0, h));
  w.bodies.push_back(std::move(b));
  w.gravity = Vec3(0, 0, -g);
  w.externalForces.push_back(std::make_unique<collide::GroundContact>(collide::GroundSettings{}));
  w.initialize();
  const double expected = std::sqrt(2 * h / g);
  double impact = -1, lowest = 1;
  while (w.time < expected + 0.2) {
    w.step();
    double zmin = INFINITY;
    for (const Vec3& x : w.bodies[0].mesh.world) zmin = std::min(zmin, x.z());
    if (impact < 0 && zmin < 0) impact = w.time;
    lowest = std::min(lowest, zmin);
  }
  // The crossing is found to within one step (~1e-5 s here), far inside 1%.
  EXPECT_NEAR(impact, expected, 0.01 * expected);
  // Penetration at impact speed sqrt(2 g h) = 3.1 m/s stays below a quarter of the
  // element size (0.033 m) at the automatic stiffness (lambda + 2 mu) / h_alt.
  EXPECT_GT(lowest, -0.25 * 0.1 / 3);
}
