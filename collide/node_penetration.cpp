#include "collide/node_penetration.hpp"

#include <algorithm>
#include <limits>

namespace fracture::collide {

NodePenetration nodePenetration(const Eigen::Vector3d& point, const Tet& tet, unsigned face_mask) {
  NodePenetration result;
  // Distances in the tet's own frame keep the precision of its size.
  Tet local;
  for (int i = 0; i < 4; ++i) local[i] = tet[i] - tet[0];
  const Eigen::Vector3d x = point - tet[0];
  if (sixSignedVolume(local) == 0.0) return result;
  const TetPlanes planes = tetPlanes(local);
  double nearest = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (int f = 0; f < 4; ++f) {
    const double s = planes.signedDistance(f, x);
    inside &= s < 0.0;
    if ((face_mask >> f & 1u) && -s < nearest) {
      nearest = -s;
      result.face = f;
    }
  }
  result.weights = barycentricCoordinates(tet, point);
  if (!inside || result.face < 0) {
    result.face = -1;
    result.inside = inside;
    return result;
  }
  result.inside = true;
  result.depth = nearest;
  result.normal = planes.normal[result.face];
  return result;
}

}  // namespace fracture::collide
