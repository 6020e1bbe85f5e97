#include "app/study/probes/probed_run.hpp"

#include <algorithm>

#include "sim/error.hpp"

namespace fracture::app {

Extent extentOf(const sim::TetMesh& m) {
  Extent e;
  for (const sim::Vec3& u : m.material) e.minX = std::min(e.minX, u.x()), e.maxX = std::max(e.maxX, u.x());
  for (std::size_t n = 0; n < m.nodeCount(); ++n)
    if (m.material[n].x() > e.maxX - 1e-9 * (e.maxX - e.minX)) e.tip.push_back(n);
  return e;
}

const Shape& requireShape(const ProbedRun& r, Shape::Type type, const char* what) {
  const Shape& s = r.scene.bodies[r.b].shape;
  if (s.type != type)
    throw inputError(r.probe.where + ": this measure needs body '" + r.scene.bodies[r.b].name + "' to be a " + what);
  return s;
}

sim::Vec3 centreOfMass(const sim::World& world) {
  sim::Vec3 c = sim::Vec3::Zero();
  double mass = 0;
  for (const sim::Body& body : world.bodies)
    for (std::size_t n = 0; n < body.mesh.nodeCount(); ++n) c += body.mesh.mass[n] * body.mesh.world[n], mass += body.mesh.mass[n];
  return sim::Vec3(c / mass);
}

}  // namespace fracture::app
