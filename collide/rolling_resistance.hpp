#pragma once
// Rolling resistance: a torque that resists a piece rolling (or rocking) on the ground.
// docs/contact.md, "Rolling resistance (the ground)". Not in the paper, whose contact has
// no resistance to rolling: a departure that scenes opt into (`rolling_resistance`, default 0).
//
// Why. Coulomb friction does no work on a piece rolling without slip (its contact point
// is at rest), and the restitution damper (restitution.hpp) acts only while the contact
// point leaves the surface, which a rolling piece's does not. A half bowl rolling or
// rocking on its rim then keeps its kinetic energy (scenes/bowl_edge.yaml's header).
//
// The law, per fragment of a body and per surface it presses on, each step, from the
// fragment's rigid motion (fragmentMotions, restitution.hpp: mass M, centre c, inertia I,
// angular velocity w):
//  - its contact as the restitution damper's: n along the resultant F of the surface's
//    elastic normal forces on it, p their |f|-weighted centroid;
//  - the rolling part of its spin, w_t = w - (w.n) n (spin about n is not rolling);
//  - the lever R_eff = max(0, (c - p).n), the height of its centre above its contact: a
//    sphere's or a cylinder's radius when it rolls, so mu_r is the usual dimensionless
//    coefficient of rolling resistance (resisting force over load for a round body) and the
//    deceleration it gives does not depend on the piece's size: (5/7) mu_r g for a sphere
//    rolling without slip, (2/3) mu_r g for a solid cylinder;
//  - a couple T = -tau w_t / |w_t| with tau = min(mu_r |F| R_eff, 0.5 |w_t| / (h s)),
//    s = u.I^-1 u (u = w_t / |w_t|): by itself one step takes at most half of w_t off, so it
//    never reverses the rolling (the restitution damper's 0.5 / (h w_n) cap); h is the
//    step being taken;
//  - a couple acts on the rigid motion alone: node i gets m_i alpha x (x_i - c),
//    alpha = I^-1 T. These sum to zero force and to the moment I alpha = T about c (I from
//    the same lumped masses), give every node a rigid acceleration (no strain), and their
//    power is sum m_i v_i.(alpha x (x_i - c)) = alpha.L = T.w = -tau |w_t| <= 0.
// The ground's friction then supplies the force that slows the centre, as for a real
// rolling body. A piece at rest or sliding without turning (w = 0) gets nothing.
#include <cstdint>
#include <vector>

#include "collide/restitution.hpp"
#include "sim/body.hpp"

namespace fracture::collide {

/// The law's torque magnitude tau (N m, >= 0): min(coefficient * push * lever,
/// 0.5 spin / (step * inverse_inertia)), 0 if any input is not positive. `spin` |w_t|
/// (1/s), `inverse_inertia` u.I^-1 u (1/(kg m^2)).
double rollingTorque(double coefficient, double push, double lever, double spin, double inverse_inertia,
                     double step);

/// The law, turned into node forces from a gather the caller made (FragmentContacts,
/// restitution.hpp: GroundContact shares one with the restitution damper).
class RollingResistance {
public:
  /// `coefficient` mu_r >= 0 (dimensionless); 0 switches it off.
  explicit RollingResistance(double coefficient = 0) : coefficient_(coefficient) {}
  bool active() const { return coefficient_ > 0; }

  /// Adds the couples' node forces for every fragment `contacts` gathered for `body`;
  /// `motion` = contacts.motions(body.mesh), `step` the step being taken (0: off).
  /// Returns the number of fragments that got a couple.
  int apply(const sim::Body& body, const FragmentContacts& contacts, const std::vector<FragmentMotion>& motion,
            double step, std::vector<sim::Vec3>& force) const;

private:
  double coefficient_ = 0;
};

}  // namespace fracture::collide
