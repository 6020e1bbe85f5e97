#pragma once
// Penalty Coulomb friction shared by every contact (ground, tet-tet, rigid obstacles).
// The paper has none (O'Brien & Hodgins 1999 sec. 3.3); bowls on a floor need it.
#include <Eigen/Core>

namespace fracture::collide {

struct FrictionSettings {
  /// Coulomb coefficient mu (dimensionless); 0 turns friction off.
  double coefficient = 0.0;
  /// Regularization speed v_eps, m/s: below it the friction is a viscous drag that grows
  /// linearly with the slip speed instead of a force of constant size whose direction
  /// flips every step (chatter). 1 mm/s is slow against any impact (m/s) and against the
  /// creep a resting body shows at the default contact damping.
  double regularizationVelocity = 1e-3;
};

/// Tangential force on side A at one contact:
///   f_t = -gamma v_t,   gamma = mu f_n / max(|v_t|, v_eps),
/// so |f_t| = mu f_n (Coulomb) above v_eps and grows linearly from zero below it; never
/// more than mu f_n. With `step` h > 0 and `inverse_mass` = the contact point's inverse
/// effective mass for relative motion (sum_i w_i^2 / m_i over both sides' nodes, 1/kg),
/// gamma is further capped at 0.5 / (h inverse_mass): one explicit step then removes at
/// most half the slip velocity and never reverses it, so sticking is stable at any
/// f_n. Callers pass the step being taken (sim::ExternalForce::beginStep): the cap holds
/// for the step it acts over, a short one included. `v_t`: relative tangential velocity of A against B at the point, m/s (normal part
/// already removed); `normal_force`: f_n >= 0, N.
Eigen::Vector3d frictionForce(const FrictionSettings& settings, double normal_force,
                              const Eigen::Vector3d& tangential_velocity, double inverse_mass,
                              double step);

/// frictionForce's gamma (N s/m), so that f_t = -gamma v_t: 0 when friction is off or
/// f_n is not positive. Patches that share a node are capped together after it
/// (collide/shared_stick_cap.hpp).
double frictionGain(const FrictionSettings& settings, double normal_force, double slip_speed,
                    double inverse_mass, double step);

}  // namespace fracture::collide
