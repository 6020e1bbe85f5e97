#pragma once
// Isotropic material of docs/method.md section 2 with Table 1's parameter names.
#include <limits>
#include <string>

namespace fracture::sim {

struct Material {
  std::string name;
  double lambda = 0;     // first Lame constant, N/m^2
  double mu = 0;         // shear modulus, N/m^2
  double phi = 0;        // viscous counterpart of lambda, N s/m^2
  double psi = 0;        // viscous counterpart of mu, N s/m^2
  double density = 0;    // rho, kg/m^3
  // tau: failure threshold on the separation tensor's largest eigenvalue, N.
  // Infinite means the material cannot break and pays nothing for fracture.
  double toughness = std::numeric_limits<double>::infinity();

  bool breakable() const { return toughness < std::numeric_limits<double>::infinity(); }
  // Dilatational (P-wave) modulus lambda + 2 mu; c = sqrt(pWaveModulus / rho).
  double pWaveModulus() const { return lambda + 2 * mu; }
  double dilatationalWaveSpeed() const;
  double youngsModulus() const;
  double poissonRatio() const;
  // Ratio of viscous to elastic moduli, s: the largest of the shear, bulk and
  // dilatational ratios, so that a mode of angular frequency w has damping ratio
  // at most w * dampingTime() / 2 (used for the damped stable step).
  double dampingTime() const;

  static Material fromYoungPoisson(double youngs, double poisson);
};

}  // namespace fracture::sim
