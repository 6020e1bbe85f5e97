#include "app/run/mesh_check.hpp"

#include <sstream>

#include "sim/error.hpp"

namespace fracture::app {

MeshCheck::MeshCheck(const sim::World& world) {
  for (const auto& b : world.bodies) reference_.push_back(sim::referenceOf(b.mesh, b.materials()));
}

void MeshCheck::check(const sim::World& world, int frame) const {
  for (std::size_t b = 0; b < world.bodies.size() && b < reference_.size(); ++b) {
    const auto bad = sim::checkMeshInvariants(world.bodies[b].mesh, reference_[b]);
    if (bad.empty()) continue;
    std::ostringstream m;
    m << "--check-mesh: body '" << world.bodies[b].name << "' broke a mesh invariant at frame " << frame
      << " (t = " << world.time << " s, step " << world.steps << "): " << bad.front() << " (" << bad.size()
      << " violation" << (bad.size() > 1 ? "s" : "")
      << "); the frames before it are kept. Try a smaller integrator.time_step; if it persists, report the scene";
    throw Error(ErrorKind::Unstable, m.str());
  }
}

}  // namespace fracture::app
