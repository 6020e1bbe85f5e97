#pragma once
// A toughness that varies through a body (the paper's future work: materials that vary),
// as a factor on each node's threshold tau_n (fracture_threshold.hpp), evaluated at the
// node's material (rest) position, so a split's two copies of a node keep the same value:
//  - random: a lognormal factor with mean 1 and coefficient of variation `spread`,
//    spatially correlated over `correlation_length` (covariance of its logarithm
//    exp(-r^2 / (2 l^2))), drawn from `seed`: the same seed gives the same bits;
//  - weak planes: within width / 2 of a plane the factor is multiplied by `factor` (a
//    scored pane, a mortar joint).
// Without it a body under uniform tension starts cracks at many nodes at once, wherever
// the mesh happens to concentrate the stress; with it the weakest place breaks first.
//
// The random field is a sum of random Fourier modes (Rahimi and Recht's random features
// for the Gaussian kernel): g(x) = sqrt(2 / M) sum_i cos(k_i . x + phi_i) with
// k_i ~ N(0, I / l^2) and phi_i ~ U[0, 2 pi), so E[g] = 0, Var g = 1 and
// E[g(x) g(x + r)] = E[cos(k . r)] = exp(-|r|^2 / (2 l^2)); with M = 256 modes g is close
// to Gaussian (a sum of many independent terms). The factor is exp(s g - s^2 / 2) with
// s^2 = ln(1 + spread^2): mean 1 and coefficient of variation `spread` for Gaussian g.
// The draws use std::mt19937_64 (its sequence is fixed by the standard) and Box-Muller
// written out, so the field does not depend on the standard library's distributions.
#include <cstdint>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct WeakPlane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit
  double width = 0;             // m: the band |normal . (x - point)| <= width / 2
  double factor = 1;            // multiplies the toughness inside the band
};

struct ToughnessFieldSettings {
  double spread = 0;             // coefficient of variation of the random factor (0: none)
  double correlationLength = 0;  // l, m
  std::uint64_t seed = 1;
  std::vector<WeakPlane> weakPlanes;
};

class ToughnessField {
public:
  static constexpr int kModes = 256;
  explicit ToughnessField(ToughnessFieldSettings settings);
  // The factor at material position x: > 0.
  double factor(const Vec3& x) const;
  // The standard Gaussian part g(x) of the random factor (0 without one).
  double gaussian(const Vec3& x) const;
  const ToughnessFieldSettings& settings() const { return settings_; }

private:
  ToughnessFieldSettings settings_;
  std::vector<Vec3> wave_;      // k_i, 1/m
  std::vector<double> phase_;   // phi_i
  double logSpread_ = 0;        // s
};

}  // namespace fracture::sim
