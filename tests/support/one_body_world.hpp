#pragma once
// A World holding one body (named "test") of `mesh` and `material` under `gravity`, not
// yet initialized: the set-up of the whole-world tests.
#include <utility>

#include "sim/world.hpp"

namespace fracture::test {

inline sim::World oneBodyWorld(sim::TetMesh mesh, const sim::Material& material,
                               const sim::Vec3& gravity = sim::Vec3::Zero()) {
  sim::World w;
  sim::Body b;
  b.name = "test";
  b.material = material;
  b.mesh = std::move(mesh);
  w.bodies.push_back(std::move(b));
  w.gravity = gravity;
  return w;
}

}  // namespace fracture::test
