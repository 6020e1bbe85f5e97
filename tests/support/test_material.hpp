#pragma once
// The one material the tests build by hand: an isotropic solid from Young's modulus and
// Poisson's ratio, with an optional toughness (N, the paper's tau; infinite: never
// cracks) and Rayleigh-style viscosity phi = t lambda, psi = t mu for a damping time t (s).
#include <limits>

#include "sim/material.hpp"

namespace fracture::test {

inline sim::Material testMaterial(double youngs = 1e6, double poisson = 0.25, double density = 1000,
                                  double toughness = std::numeric_limits<double>::infinity(),
                                  double dampingTime = 0) {
  sim::Material m = sim::Material::fromYoungPoisson(youngs, poisson);
  m.name = "test";
  m.density = density;
  m.toughness = toughness;
  m.phi = dampingTime * m.lambda;
  m.psi = dampingTime * m.mu;
  return m;
}

}  // namespace fracture::test
