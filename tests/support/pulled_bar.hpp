#pragma once
// A bar of tests/sim/test_fracture_meshes.hpp's grid along the grid x axis, placed by
// `g.rotation`, with both end faces clamped; the far end is driven along the axis at
// `speed` (m/s; negative pushes), in a World with a fracture stage and no gravity.
#include <memory>

#include "sim/fracture.hpp"
#include "sim/mesh_invariants.hpp"
#include "sim/test_fracture_meshes.hpp"  // tests/sim/
#include "sim/world.hpp"

namespace fracture::test {

struct PulledBar {
  sim::testing::GridSpec grid;
  sim::Material material;
  sim::World world;
  sim::FractureStage* stage = nullptr;
  sim::Vec3 axis;
  double length;
  double speed;
  sim::MeshReference reference;

  PulledBar(const sim::testing::GridSpec& g, const sim::Material& m, double speed_,
            const sim::FractureSettings& settings = {})
      : grid(g), material(m), speed(speed_) {
    axis = g.rotation * sim::Vec3::UnitX();
    length = g.nx * g.h;
    sim::Body body;
    body.name = "bar";
    body.material = m;
    body.mesh = sim::testing::buildGridMesh(g, m);
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) {
      const double s = alongAxis(body.mesh.material[n]);
      if (s < 1e-9 || s > length - 1e-9) body.mesh.fixed[n] = 1;
    }
    reference = sim::referenceOf(body.mesh, m.density);
    world.bodies.push_back(std::move(body));
    world.gravity = sim::Vec3::Zero();
    auto s = std::make_unique<sim::FractureStage>(settings);
    stage = s.get();
    world.postStepStages.push_back(std::move(s));
    world.monitor.runawayFactor = 1e30;  // the driven end pumps energy in on purpose
    world.initialize();
  }

  double alongAxis(const sim::Vec3& materialPosition) const { return axis.dot(materialPosition - grid.offset); }

  // Moves the driven end (every fixed node at the far end, duplicates included), then steps.
  void step() {
    sim::TetMesh& mesh = world.bodies[0].mesh;
    const double h = world.timeStep();
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
      if (mesh.fixed[n] && alongAxis(mesh.material[n]) > length / 2) {
        mesh.world[n] += h * speed * axis;
        mesh.velocity[n] = speed * axis;
      }
    world.step();
  }

  double strain() const { return speed * world.time / length; }
};

}  // namespace fracture::test
