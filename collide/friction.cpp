#include "collide/friction.hpp"

#include <algorithm>

namespace fracture::collide {

double frictionGain(const FrictionSettings& settings, double normal_force, double slip_speed,
                    double inverse_mass, double step) {
  if (!(settings.coefficient > 0.0) || !(normal_force > 0.0)) return 0.0;
  double gamma = settings.coefficient * normal_force / std::max(slip_speed, settings.regularizationVelocity);
  if (step > 0.0 && inverse_mass > 0.0) gamma = std::min(gamma, 0.5 / (step * inverse_mass));
  return gamma;
}

Eigen::Vector3d frictionForce(const FrictionSettings& settings, double normal_force,
                              const Eigen::Vector3d& tangential_velocity, double inverse_mass,
                              double step) {
  if (!(settings.coefficient > 0.0) || !(normal_force > 0.0)) return Eigen::Vector3d::Zero();
  return -frictionGain(settings, normal_force, tangential_velocity.norm(), inverse_mass, step) *
         tangential_velocity;
}

}  // namespace fracture::collide
