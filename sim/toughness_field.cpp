#include "sim/toughness_field.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace fracture::sim {

namespace {

// Uniform in (0, 1) from the top 53 bits: never 0, so the logarithm below is finite.
double uniform(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

// A standard normal draw (Box-Muller, one of the pair).
double normal(std::mt19937_64& rng) {
  const double u = uniform(rng), v = uniform(rng);
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
}

}  // namespace

ToughnessField::ToughnessField(ToughnessFieldSettings settings) : settings_(std::move(settings)) {
  if (!(settings_.spread > 0) || !(settings_.correlationLength > 0)) return;
  logSpread_ = std::sqrt(std::log1p(settings_.spread * settings_.spread));
  std::mt19937_64 rng(settings_.seed);
  wave_.resize(kModes);
  phase_.resize(kModes);
  for (int i = 0; i < kModes; ++i) {
    for (int d = 0; d < 3; ++d) wave_[i][d] = normal(rng) / settings_.correlationLength;
    phase_[i] = 2 * std::numbers::pi * uniform(rng);
  }
}

double ToughnessField::gaussian(const Vec3& x) const {
  double sum = 0;
  for (std::size_t i = 0; i < wave_.size(); ++i) sum += std::cos(wave_[i].dot(x) + phase_[i]);
  return wave_.empty() ? 0.0 : std::sqrt(2.0 / static_cast<double>(wave_.size())) * sum;
}

double ToughnessField::factor(const Vec3& x) const {
  double f = wave_.empty() ? 1.0 : std::exp(logSpread_ * gaussian(x) - 0.5 * logSpread_ * logSpread_);
  for (const WeakPlane& p : settings_.weakPlanes)
    if (std::abs(p.normal.dot(x - p.point)) <= 0.5 * p.width) f *= p.factor;
  return f;
}

}  // namespace fracture::sim
