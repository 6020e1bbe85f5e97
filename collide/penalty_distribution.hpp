#pragma once
// Penalty forces of the overlap-volume contact (O'Brien & Hodgins 1999, sec. 3.3) and
// their distribution to tet nodes so that linear and angular momentum are conserved.
#include "collide/overlap_volume.hpp"

namespace fracture::collide {

/// Splits a force f applied at point c over the tet's nodes: node i gets w_i f, with
/// w = barycentricCoordinates(tet, c).
///
/// Why this reproduces the point force exactly: the barycentric coordinates satisfy
///   sum_i w_i = 1            (w_0 is defined as 1 - w_1 - w_2 - w_3), and
///   sum_i w_i p_i = c        (p_0 + sum_{i>0} w_i (p_i - p_0) = c by Cramer's rule).
/// Net force: sum_i w_i f = (sum_i w_i) f = f.
/// Net moment about any point o: sum_i (p_i - o) x (w_i f) = (sum_i w_i p_i - o sum_i w_i) x f
///   = (c - o) x f, the moment of f applied at c.
/// For c inside the tet (the overlap centroid always is: A n B is a convex subset of both)
/// all w_i lie in [0, 1]. Forces in N, positions in m.
TetNodeVectors distributePointForce(const Tet& tet, const Eigen::Vector3d& point,
                                    const Eigen::Vector3d& force);

/// The linear FEM velocity field at a point, sum_i w_i(point) v_i, m/s.
Eigen::Vector3d interpolateVelocity(const Tet& tet, const TetNodeVectors& node_velocity,
                                    const Eigen::Vector3d& point);

/// Coefficients of the overlap penalty. Both scale with the overlap volume V, so the
/// force starts from zero as the tets begin to touch (no impulsive jump).
struct PenaltyParameters {
  double stiffness = 0.0;  ///< k, N/m^3: elastic magnitude k V
  double damping = 0.0;    ///< c, N s/m^4: dissipative magnitude -c V v_n
};

/// The penalty on one tet pair: force_on_a at `point`, and its reaction -force_on_a at
/// the same point on B, each split over its tet's nodes by distributePointForce. Since
/// the two point forces are equal and opposite and share their line of action, the
/// eight node forces sum to zero and their moments cancel about any point: contact
/// conserves linear and angular momentum exactly (up to rounding).
struct PairPenalty {
  Eigen::Vector3d force_on_a = Eigen::Vector3d::Zero();  ///< N; the force on B is its negation
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       ///< application point: the overlap centroid, world, m
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();   ///< separatingDirection(): unit, pushes A out of B
  TetNodeVectors nodes_a = zeroNodeVectors();                             ///< N, node-indexed as tet a
  TetNodeVectors nodes_b = zeroNodeVectors();                             ///< N, node-indexed as tet b
};

/// Elastic penalty: force_on_a = stiffness V n, n = separatingDirection(overlap, a, b).
/// Zero when the overlap is empty or has no direction.
PairPenalty overlapPenalty(const Tet& a, const Tet& b, const TetOverlap& overlap, double stiffness);

/// Elastic plus normal damping. With v_rel = v_A(c) - v_B(c), both interpolated
/// barycentrically at the centroid c from the node velocities (m/s), and v_n = v_rel.n
/// (negative while A moves deeper into B):
///   force_on_a = max(0, k V - c V v_n) n.
/// The damping term opposes the normal relative motion (it dissipates: its power
/// -c V v_n^2 is never positive); the clamp at zero keeps the contact from pulling the
/// tets together as they separate. Tangential relative motion is left undamped (no
/// friction in this model).
PairPenalty overlapPenalty(const Tet& a, const TetNodeVectors& velocity_a, const Tet& b,
                           const TetNodeVectors& velocity_b, const TetOverlap& overlap,
                           const PenaltyParameters& parameters);

}  // namespace fracture::collide
