#pragma once
// A free bar of tests/sim/test_fracture_meshes.hpp's grid, set in motion with the
// velocity field v = rate (s - L/2) axis (its halves flying apart), in a World with a
// fracture stage and no gravity. Tension builds everywhere until unloading waves from
// the free ends meet in the middle, so the middle is loaded the most.
#include <memory>

#include "sim/fracture.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/test_fracture_meshes.hpp"  // tests/sim/
#include "sim/world.hpp"

namespace fracture::test {

// The irregular bar most fracture tests pull apart: 0.48 m x 0.12 m x 0.12 m, 648
// elements, interior nodes jittered, in an arbitrary orientation and place.
inline sim::testing::GridSpec irregularBar() {
  sim::testing::GridSpec g;
  g.nx = 12, g.ny = 3, g.nz = 3;
  g.h = 0.04;
  g.jitter = 0.2;
  g.seed = 17;
  g.rotation = sim::testing::arbitraryRotation();
  g.offset = sim::Vec3(0.2, -0.1, 0.5);
  return g;
}

// Its material: E 1e7 Pa, nu 0.25, rho 1000, damping time 2e-5 s, the given toughness.
inline sim::Material barMaterial(double toughness) { return testMaterial(1e7, 0.25, 1000, toughness, 2e-5); }

struct FlyingApartBar {
  sim::World world;
  sim::FractureStage* stage = nullptr;
  sim::Vec3 axis;
  double length;
  sim::MeshReference reference;
  sim::testing::GridSpec grid;

  FlyingApartBar(const sim::testing::GridSpec& g, const sim::Material& m, double rate,
                 const sim::FractureSettings& settings)
      : grid(g) {
    axis = g.rotation * sim::Vec3::UnitX();
    length = g.nx * g.h;
    sim::Body body;
    body.name = "bar";
    body.material = m;
    body.mesh = sim::testing::buildGridMesh(g, m);
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n)
      body.mesh.velocity[n] = rate * (alongAxis(body.mesh.material[n]) - length / 2) * axis;
    reference = sim::referenceOf(body.mesh, m.density);
    world.bodies.push_back(std::move(body));
    world.gravity = sim::Vec3::Zero();
    auto s = std::make_unique<sim::FractureStage>(settings);
    stage = s.get();
    world.postStepStages.push_back(std::move(s));
    world.initialize();
  }
  double alongAxis(const sim::Vec3& materialPosition) const { return axis.dot(materialPosition - grid.offset); }
};

}  // namespace fracture::test
