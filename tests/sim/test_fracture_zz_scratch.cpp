#include <gtest/gtest.h>
#include <cstdlib>
#include <iostream>
#include "sim/fracture.hpp"
#include "sim/fragments.hpp"
#include "sim/world.hpp"
#include "test_fracture_meshes.hpp"
namespace fracture::sim {
TEST(Scratch, ThinBar) {
  testing::GridSpec g;
  g.nx = std::atoi(std::getenv("NX")); g.ny = g.nz = std::atoi(std::getenv("NY"));
  g.h = 0.04; g.jitter = 0.2; g.seed = 17; g.rotation = testing::arbitraryRotation();
  Material m = testing::testMaterial(1e7, 0.25, 1000, 1, 2e-5);
  Body body; body.material = m; body.mesh = testing::buildGridMesh(g, m);
  // toughness from uniform stretch 1%
  {
    TetMesh mesh = body.mesh; const Vec3 axis = g.rotation * Vec3::UnitX();
    for (std::size_t n = 0; n < mesh.nodeCount(); ++n) mesh.world[n] += 0.01 * axis * axis.dot(mesh.material[n]);
    SeparationScratch s; std::vector<Mat3> z; separationTensors(mesh, m, s, z);
    double best = 0; for (auto& q : z) best = std::max(best, largestEigenpair(q).value);
    body.material.toughness = best;
  }
  const Vec3 axis = g.rotation * Vec3::UnitX(); const double L = g.nx * g.h; const double rate = std::atof(std::getenv("RATE"));
  for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) body.mesh.velocity[n] = rate * (axis.dot(body.mesh.material[n]) - L/2) * axis;
  World w; w.bodies.push_back(std::move(body)); w.gravity = Vec3::Zero();
  auto st = std::make_unique<FractureStage>(); FractureStage* stage = st.get(); w.postStepStages.push_back(std::move(st));
  w.initialize();
  std::size_t pieces = 1;
  while (w.time < std::atof(std::getenv("TEND")) && pieces < 2) { w.step(); if (w.steps % 10 == 0) pieces = fragments(w.bodies[0].mesh).size(); }
  std::cout << "pieces " << pieces << " t " << w.time << " splits " << stage->total().nodesSplit << " dt " << w.timeStep() << " steps " << w.steps << "\n";
  for (auto& f : fragments(w.bodies[0].mesh)) std::cout << "  frag " << f.elements << " vol " << f.volume << "\n";
}
}
