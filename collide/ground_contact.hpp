#pragma once
// Contact with a rigid half-space (the ground) by the overlap-volume penalty,
// specialised to a plane: V is the volume of an element below the plane
// (halfspace_overlap.hpp) and the contact law (contact_law.hpp, docs/contact.md) acts on it. Potential
// law (the default): the hydrostatic energy k psi, psi = the integral of the depth over
// V (halfSpacePotential), node forces -k dpsi/dx_i (the pressure k d on the element's
// submerged faces) and the damping along dV. Paper law (docs/contact.md): force k V
// along the plane normal at the centroid of that volume. Under both, the sum over a
// body is k times the body's volume below the plane, so it does not depend on the
// tessellation.
// Friction (optional): penalty Coulomb at the centroid, see collide/friction.hpp.
#include <algorithm>
#include <map>
#include <vector>

#include "collide/contact_law.hpp"
#include "collide/restitution.hpp"
#include "collide/rolling_resistance.hpp"
#include "collide/shared_stick_cap.hpp"
#include "sim/external_force.hpp"

namespace fracture::collide {

struct GroundSettings {
  sim::Vec3 normal = sim::Vec3::UnitZ();  // unit, pointing out of the ground
  double offset = 0;                      // the surface is normal.x = offset, m
  ContactLaw law = ContactLaw::Potential;  // contact_law.hpp
  // Penalty stiffness k, N/m^3 (pressure per metre of penetration) under both laws.
  // 0: automatic, (lambda + 2 mu) / h per body, h its mean smallest element altitude,
  // so a penetration of one element height costs a strain-of-one pressure.
  double stiffness = 0;
  // Normal damping as a fraction of the body's acoustic impedance rho c: a pressure
  // -damping * rho c v_n on the contact patch. At 1 it absorbs a normally incident
  // elastic wave completely (an infinitely deep floor of the same material); at the
  // default 0.5 a wave hitting the floor keeps (1-0.5)^2/(1+0.5)^2 = 11% of its
  // energy, so a dropped body loses most of its impact energy and comes to rest.
  // Like the stiffness term it integrates over the patch area, so it does not
  // depend on the tessellation.
  double damping = 0.5;
  // Coulomb coefficient against the ground (0: frictionless), and its regularization.
  double friction = 0;
  double frictionVelocity = 1e-3;  // m/s, see FrictionSettings
  // The share of normal speed a piece keeps when it bounces (collide/restitution.hpp):
  // a damper on each fragment's rigid motion while it leaves the ground. 1: none.
  double restitution = 0.3;
  // Dimensionless coefficient of rolling resistance mu_r (collide/rolling_resistance.hpp):
  // a couple of at most mu_r |F_n| R_eff against each fragment's rolling. 0: none (the
  // paper has none).
  double rollingResistance = 0;
};

class GroundContact : public sim::ExternalForce {
public:
  explicit GroundContact(GroundSettings settings)
      : settings_(settings), restitution_(settings.restitution), rolling_(settings.rollingResistance) {}
  std::string_view name() const override { return "ground"; }
  void addForces(std::span<const sim::Body> bodies, double time, sim::NodeForces& force) override;
  void addForceDifferential(std::span<const sim::Body> bodies, double time, const sim::NodeForces& dx,
                            const sim::NodeForces& dv, sim::NodeForces& df) override;
  void addNodeOmegaSq(const sim::Body& body, std::vector<double>& nodeOmegaSq) const override;
  bool markNodesInReach(std::span<const sim::Body> bodies, std::size_t b, double reach,
                        std::vector<std::uint8_t>& mark) const override;
  double dampingRateBound(const sim::Body& body) const override;
  // Potential law: k psi per element (exact). Paper law, approximate: k V^2 / (2 A) per
  // element (exact for a flat face pressed in).
  double potentialEnergy(std::span<const sim::Body> bodies) const override;
  // The step the dampers' and the friction's caps take (sim/external_force.hpp).
  void beginStep(double h) override { step_ = h; }
  // Checkpoints (collide/contact_state.cpp): the automatic stiffness per body and the
  // step last begun.
  void saveState(sim::StateWriter& out, std::span<const sim::Body> bodies) const override;
  void loadState(sim::StateReader& in, std::span<const sim::Body> bodies) override;

  const GroundSettings& settings() const { return settings_; }
  double stiffnessFor(const sim::Body& body) const;

private:
  GroundSettings settings_;
  // Automatic stiffness per body, fixed from the mesh it first sees so that contact
  // does not change character as fracture refines the mesh.
  mutable std::map<const sim::Body*, double> stiffness_;
  SharedStickCap stickCap_;  // the friction's cap over elements sharing a node, per step
  double step_ = 0;  // s, the step being taken (beginStep); 0 before the first
  Restitution restitution_;    // the damper's law (its own gather, for rigid_contact, unused here)
  RollingResistance rolling_;  // the rolling resistance's law
  FragmentContacts contacts_;  // per-pass scratch and the fragments' labels (no state), for both
};

}  // namespace fracture::collide
