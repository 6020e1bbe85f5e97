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
