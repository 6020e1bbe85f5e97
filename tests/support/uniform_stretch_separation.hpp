#pragma once
// The largest separation eigenvalue (the paper's failure measure, docs/method.md sec. 5)
// over the nodes of a grid bar (tests/sim/test_fracture_meshes.hpp) stretched statically
// and uniformly along its axis by `strain`: the scale a test sets the toughness against,
// so that the bar breaks at about that strain.
#include <algorithm>
#include <vector>

#include "sim/separation_tensor.hpp"
#include "sim/test_fracture_meshes.hpp"  // tests/sim/

namespace fracture::test {

inline double uniformStretchSeparation(const sim::testing::GridSpec& g, const sim::Material& m, double strain) {
  sim::TetMesh mesh = sim::testing::buildGridMesh(g, m);
  const sim::Vec3 axis = g.rotation * sim::Vec3::UnitX();
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    mesh.world[n] += strain * axis * axis.dot(mesh.material[n] - g.offset);
  sim::SeparationScratch scratch;
  std::vector<sim::Mat3> zeta;
  sim::separationTensors(mesh, m, scratch, zeta);
  double best = 0;
  for (const sim::Mat3& z : zeta) best = std::max(best, sim::largestEigenpair(z).value);
  return best;
}

}  // namespace fracture::test
