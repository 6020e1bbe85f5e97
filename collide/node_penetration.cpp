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

NodePenalty nodePenalty(const NodePenetration& penetration, double stiffness, double damping,
                        const Eigen::Vector3d& node_velocity, const TetNodeVectors& tet_velocity) {
  NodePenalty penalty;
  if (!penetration.inside || penetration.face < 0) return penalty;
  const Eigen::Vector4d& w = penetration.weights;
  const Eigen::Vector3d v_tet =
      w[0] * tet_velocity[0] + w[1] * tet_velocity[1] + w[2] * tet_velocity[2] + w[3] * tet_velocity[3];
  const double v_n = (node_velocity - v_tet).dot(penetration.normal);
  const double magnitude = std::max(0.0, stiffness * penetration.depth - damping * v_n);
  penalty.on_node = magnitude * penetration.normal;
  for (int i = 0; i < 4; ++i) penalty.on_tet[i] = -w[i] * penalty.on_node;
  return penalty;
}

}  // namespace fracture::collide
