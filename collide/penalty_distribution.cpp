#include "collide/penalty_distribution.hpp"

#include <algorithm>

namespace fracture::collide {

TetNodeVectors distributePointForce(const Tet& tet, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& force) {
  const Eigen::Vector4d w = barycentricCoordinates(tet, point);
  TetNodeVectors node_force;
  for (int i = 0; i < 4; ++i) node_force[i] = w[i] * force;
  return node_force;
}

Eigen::Vector3d interpolateVelocity(const Tet& tet, const TetNodeVectors& node_velocity,
                                    const Eigen::Vector3d& point) {
  const Eigen::Vector4d w = barycentricCoordinates(tet, point);
  return w[0] * node_velocity[0] + w[1] * node_velocity[1] + w[2] * node_velocity[2] +
         w[3] * node_velocity[3];
}

namespace {

PairPenalty applyAtCentroid(const Tet& a, const Tet& b, const TetOverlap& overlap,
                            const Eigen::Vector3d& direction, double magnitude) {
  PairPenalty penalty;
  penalty.point = overlap.centroid;
  penalty.direction = direction;
  penalty.force_on_a = magnitude * direction;
  penalty.nodes_a = distributePointForce(a, overlap.centroid, penalty.force_on_a);
  penalty.nodes_b = distributePointForce(b, overlap.centroid, -penalty.force_on_a);
  return penalty;
}

}  // namespace

PairPenalty overlapPenalty(const Tet& a, const Tet& b, const TetOverlap& overlap, double stiffness) {
  const Eigen::Vector3d n = separatingDirection(overlap, a, b);
  return applyAtCentroid(a, b, overlap, n, stiffness * overlap.volume);
}

PairPenalty overlapPenalty(const Tet& a, const TetNodeVectors& velocity_a, const Tet& b,
                           const TetNodeVectors& velocity_b, const TetOverlap& overlap,
                           const PenaltyParameters& parameters) {
  const Eigen::Vector3d n = separatingDirection(overlap, a, b);
  const Eigen::Vector3d v_rel = interpolateVelocity(a, velocity_a, overlap.centroid) -
                                interpolateVelocity(b, velocity_b, overlap.centroid);
  const double v_n = v_rel.dot(n);
  const double magnitude =
      std::max(0.0, overlap.volume * (parameters.stiffness - parameters.damping * v_n));
  return applyAtCentroid(a, b, overlap, n, magnitude);
}

}  // namespace fracture::collide
