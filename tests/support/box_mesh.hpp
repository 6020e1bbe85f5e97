#pragma once
// Test meshes: a structured box (sim/structured_box.hpp) placed at `origin` and
// initialized, and a default material.
#include "sim/material.hpp"
#include "sim/structured_box.hpp"

namespace fracture::test {

inline sim::TetMesh boxMesh(int nx, int ny, int nz, const sim::Vec3& size, const sim::Material& m,
                            const sim::Vec3& origin = sim::Vec3::Zero()) {
  sim::TetMesh mesh = sim::structuredBox(nx, ny, nz, size);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] = mesh.material[n] += origin;
  mesh.initialize(m);
  return mesh;
}

inline sim::Material testMaterial(double youngs = 1e6, double poisson = 0.25, double density = 1000) {
  sim::Material m = sim::Material::fromYoungPoisson(youngs, poisson);
  m.name = "test";
  m.density = density;
  return m;
}

}  // namespace fracture::test
