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

bool Materials::anyBreakable() const {
  for (std::size_t i = 0; i < size(); ++i)
    if ((*this)[i].breakable()) return true;
  return false;
}

bool Materials::anyViscous() const {
  for (std::size_t i = 0; i < size(); ++i)
    if ((*this)[i].phi != 0 || (*this)[i].psi != 0) return true;
  return false;
}

double Materials::maxDampingTime() const {
  double t = (*this)[0].dampingTime();
  for (std::size_t i = 1; i < size(); ++i) t = std::max(t, (*this)[i].dampingTime());
  return t;
}

double Materials::maxPWaveModulus() const {
  double k = (*this)[0].pWaveModulus();
  for (std::size_t i = 1; i < size(); ++i) k = std::max(k, (*this)[i].pWaveModulus());
  return k;
}

double Materials::maxImpedance() const {
  auto z = [](const Material& m) { return m.density * m.dilatationalWaveSpeed(); };
  double best = z((*this)[0]);
  for (std::size_t i = 1; i < size(); ++i) best = std::max(best, z((*this)[i]));
  return best;
}

}  // namespace fracture::sim
