#pragma once
// Deterministic random numbers for rendering: every value is a hash of (pixel, sample,
// dimension), never a stream shared between threads, so a frame renders to the same
// bits for any thread count or tile order.

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <algorithm>

namespace fracture::render {

// "lowbias32" integer hash (Chris Wellons): full avalanche, cheap.
inline uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

inline uint32_t hashCombine(uint32_t a, uint32_t b) { return hash32(a ^ (hash32(b) + 0x9e3779b9U + (a << 6) + (a >> 2))); }

// Uniform in [0, 1): the top 24 bits, exactly representable as float.
inline float hashToUnit(uint32_t h) { return float(h >> 8) * (1.0f / 16777216.0f); }

// A 2D stratified pattern of `count` samples for one pixel: the unit square is cut
// into an n x n grid (n = ceil(sqrt(count))), the strata are visited in a per-pixel
// shuffled order and jittered inside. `salt` separates uses (lens, sun, AO). The
// shuffle is set up once per pixel; each sample then costs two hashes.
class StratifiedSequence {
 public:
  StratifiedSequence() = default;
  StratifiedSequence(uint32_t pixel, uint32_t count, uint32_t salt)
      : n_(uint32_t(std::ceil(std::sqrt(float(std::max(count, 1u)))))), cells_(n_ * n_),
        seed_(hashCombine(pixel, salt)) {
    // An affine permutation of the cells, (a s + b) mod cells, with a coprime to cells.
    a_ = (hash32(seed_) % cells_) | 1u;
    while (std::gcd(a_, cells_) != 1u) a_ += 2;
    b_ = hash32(seed_ + 1) % cells_;
  }

  Eigen::Vector2f operator()(uint32_t s) const {
    const uint32_t cell = (a_ * s + b_) % cells_;
    const uint32_t h = hashCombine(seed_, s);
    const float jx = hashToUnit(hash32(h));
    const float jy = hashToUnit(hash32(h ^ 0x68e31da4U));
    return {(float(cell % n_) + jx) / float(n_), (float(cell / n_) + jy) / float(n_)};
  }

 private:
  uint32_t n_ = 1, cells_ = 1, seed_ = 0, a_ = 1, b_ = 0;
};

inline Eigen::Vector2f stratified2D(uint32_t pixel, uint32_t s, uint32_t count, uint32_t salt) {
  return StratifiedSequence(pixel, count, salt)(s);
}

// Orthonormal basis with w as the third axis (Duff et al. 2017, branchless).
inline void orthonormalBasis(const Eigen::Vector3f& w, Eigen::Vector3f& u, Eigen::Vector3f& v) {
  const float sign = std::copysign(1.0f, w.z());
  const float a = -1.0f / (sign + w.z());
  const float b = w.x() * w.y() * a;
  u = {1.0f + sign * w.x() * w.x() * a, sign * b, -sign * w.x()};
  v = {b, sign + w.y() * w.y() * a, -w.y()};
}

// Cosine-weighted direction around unit n (Malley's method), for sky occlusion.
inline Eigen::Vector3f cosineHemisphere(const Eigen::Vector3f& n, const Eigen::Vector2f& xi) {
  Eigen::Vector3f u, v;
  orthonormalBasis(n, u, v);
  const float r = std::sqrt(xi.x());
  const float phi = 2.0f * std::numbers::pi_v<float> * xi.y();
  return (r * std::cos(phi)) * u + (r * std::sin(phi)) * v + std::sqrt(std::max(0.0f, 1.0f - xi.x())) * n;
}

// Uniform direction inside the cone of half-angle acos(cosMax) around unit axis: a
// point on the sun's disc, for soft shadows.
inline Eigen::Vector3f uniformCone(const Eigen::Vector3f& axis, float cosMax, const Eigen::Vector2f& xi) {
  Eigen::Vector3f u, v;
  orthonormalBasis(axis, u, v);
  const float cosTheta = 1.0f - xi.x() * (1.0f - cosMax);
  const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  const float phi = 2.0f * std::numbers::pi_v<float> * xi.y();
  return (sinTheta * std::cos(phi)) * u + (sinTheta * std::sin(phi)) * v + cosTheta * axis;
}

}  // namespace fracture::render
