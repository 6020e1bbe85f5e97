#pragma once
// Friction's stick cap over the patches that share a node.
//
// Each patch's friction f_t = -gamma_p v_t is capped on its own (collide/friction.hpp):
// gamma_p <= 0.5 / (h sum_i w_pi^2 / m_i), so that alone it takes at most half the slip
// in one explicit step. Where patches share a node (the elements of a face resting on
// the floor, a chip wedged between plates) their dampers add up: the slip's rate over
// one step is h M^-1 C, C = sum_p gamma_p w_p w_p^T (times the tangential projection),
// and its eigenvalues pass 1 when enough patches meet at a light node. The slip there
// then changes sign every step: a chatter at the step's own frequency, which the
// friction cannot damp and the viscous solve's warm start cannot predict.
//
// The shared cap scales each patch's gamma by
//   s_p = min over the patch's nodes of min(1, 0.5 / G_i),
//   G_i = (h / m_i) sum_p gamma_p |w_pi| sum_j |w_pj|,
// G_i being the Gershgorin row sum of h M^-1 C at node i (block rows; the projections
// have norm 1). After it every row sum is at most s G_i <= 0.5, and M^-1 C, similar to
// the symmetric M^-1/2 C M^-1/2, has real eigenvalues no larger: no slip mode loses more
// than half its speed in a step, however many patches share its nodes. A patch whose
// nodes are all below 0.5 is left as it was, bit for bit.
//
// One cap per contact kind (ground, fragment pairs, rigid obstacles): a node touched by
// all three has row sums at most 1.5, still below the 2 an explicit damper needs to stay
// stable.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

namespace fracture::collide {

/// One patch's friction as the shared cap sees it.
struct StickPatch {
  int count = 0;                         ///< nodes: 4 (against the ground or an obstacle) or 8
  std::array<std::size_t, 8> node{};     ///< in the caller's numbering of the nodes
  std::array<double, 8> weight{};        ///< signed: the node's force is weight_i f_t
  std::array<double, 8> inverseMass{};   ///< 1/kg, 0 for a fixed node
  double gain = 0;                       ///< gamma_p, N s/m (ContactResponse::frictionGain)
};

class SharedStickCap {
public:
  /// Starts a step of length `step` (s) over nodes numbered 0 .. nodeCount - 1.
  void begin(std::size_t nodeCount, double step);
  /// Adds a patch's share to the loads G_i of its nodes; in a fixed order, so the sums
  /// are the same bits for any thread count.
  void add(const StickPatch& patch);
  /// s_p, in (0, 1]: call after every patch of the step has been added.
  double scale(const StickPatch& patch) const;
  /// Scales the friction part of a patch's node forces by s: force_i += (s - 1) weight_i f_t.
  static void apply(double s, const StickPatch& patch, const Eigen::Vector3d& friction,
                    std::array<Eigen::Vector3d, 8>& force);
  /// One step's whole pass, as the contact kinds run it: begin, add every patch, then
  /// scale every patch's friction in its forces. `each(visit)` calls visit(stick,
  /// friction, force) for every patch of the step, in the same fixed order both times.
  template <class Each>
  void cap(std::size_t nodeCount, double step, Each each) {
    begin(nodeCount, step);
    each([&](const StickPatch& p, const Eigen::Vector3d&, std::array<Eigen::Vector3d, 8>&) { add(p); });
    each([&](const StickPatch& p, const Eigen::Vector3d& friction, std::array<Eigen::Vector3d, 8>& force) {
      apply(scale(p), p, friction, force);
    });
  }

private:
  std::vector<double> load_;  // G_i
  double step_ = 0;
};

}  // namespace fracture::collide
