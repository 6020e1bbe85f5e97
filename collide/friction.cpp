#include "collide/friction.hpp"

#include <algorithm>

namespace fracture::collide {

Eigen::Vector3d frictionForce(const FrictionSettings& settings, double normal_force,
                              const Eigen::Vector3d& tangential_velocity, double inverse_mass,
                              double step) {
  if (!(settings.coefficient > 0.0) || !(normal_force > 0.0)) return Eigen::Vector3d::Zero();
  const double slip = tangential_velocity.norm();
  double gamma = settings.coefficient * normal_force / std::max(slip, settings.regularizationVelocity);
  if (step > 0.0 && inverse_mass > 0.0) gamma = std::min(gamma, 0.5 / (step * inverse_mass));
  return -gamma * tangential_velocity;
}

}  // namespace fracture::collide
