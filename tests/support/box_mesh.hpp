#pragma once
// Test meshes: a structured box (sim/structured_box.hpp) placed at `origin` and
// initialized (testMaterial from test_material.hpp comes with it).
#include "sim/material.hpp"
#include "sim/structured_box.hpp"
#include "support/test_material.hpp"

namespace fracture::test {

inline sim::TetMesh boxMesh(int nx, int ny, int nz, const sim::Vec3& size, const sim::Material& m,
                            const sim::Vec3& origin = sim::Vec3::Zero()) {
  sim::TetMesh mesh = sim::structuredBox(nx, ny, nz, size);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] = mesh.material[n] += origin;
  mesh.initialize(m);
  return mesh;
}

}  // namespace fracture::test
