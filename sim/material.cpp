#include "sim/material.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::sim {

const char* elasticModelName(ElasticModel model) {
  return model == ElasticModel::StableNeoHookean ? "stable_neo_hookean" : "stvk";
}

double Material::dilatationalWaveSpeed() const { return std::sqrt(pWaveModulus() / density); }

double Material::youngsModulus() const { return mu * (3 * lambda + 2 * mu) / (lambda + mu); }

double Material::poissonRatio() const { return lambda / (2 * (lambda + mu)); }

double Material::dampingTime() const {
  auto ratio = [](double viscous, double elastic) { return elastic > 0 ? viscous / elastic : 0.0; };
  return std::max({ratio(psi, mu), ratio(phi + 2 * psi / 3, lambda + 2 * mu / 3),
                   ratio(phi + 2 * psi, lambda + 2 * mu)});
}

Material Material::fromYoungPoisson(double youngs, double poisson) {
  Material m;
  m.lambda = youngs * poisson / ((1 + poisson) * (1 - 2 * poisson));
  m.mu = youngs / (2 * (1 + poisson));
  return m;
}

}  // namespace fracture::sim
