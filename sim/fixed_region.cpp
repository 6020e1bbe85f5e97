#include "sim/fixed_region.hpp"

namespace fracture::sim {

bool FixedRegion::contains(const Vec3& x) const {
  if (kind == Kind::Box) return (x.array() >= boxMin.array()).all() && (x.array() <= boxMax.array()).all();
  return planeNormal.dot(x) <= planeOffset;
}

std::size_t fixNodes(TetMesh& mesh, const FixedRegion& region) {
  std::size_t count = 0;
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n)
    if (region.contains(mesh.world[n])) {
      if (!mesh.fixed[n]) ++count;
      mesh.fixed[n] = 1;
      mesh.velocity[n].setZero();
    }
  return count;
}

}  // namespace fracture::sim
