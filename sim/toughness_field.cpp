#include "sim/toughness_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "sim/triangle_closest_point.hpp"

namespace fracture::sim {

namespace {

// Uniform in (0, 1) from the top 53 bits: never 0, so the logarithm below is finite.
double uniform(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

// A standard normal draw (Box-Muller, one of the pair).
double normal(std::mt19937_64& rng) {
  const double u = uniform(rng), v = uniform(rng);
  return std::sqrt(-2 * std::log(u)) * std::cos(2 * std::numbers::pi * v);
}

// Squared distance from p to the box [lo, hi] (0 inside).
double boxDistance2(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

}  // namespace

int32_t ToughnessField::build(int32_t first, int32_t count) {
  const SurfaceFactor& s = settings_.surface;
  const auto index = static_cast<int32_t>(tree_.size());
  tree_.push_back({});
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int32_t k = first; k < first + count; ++k)
    for (const int32_t v : s.triangles[order_[k]]) {
      lo = lo.cwiseMin(s.vertices[v]);
      hi = hi.cwiseMax(s.vertices[v]);
    }
  tree_[index].lo = lo;
  tree_[index].hi = hi;
  if (count <= 4) {
    tree_[index].first = first;
    tree_[index].count = count;
    return index;
  }
  // Split at the median centroid along the box's longest side.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const auto centroid = [&](int32_t t) {
    const auto& tri = s.triangles[t];
    return s.vertices[tri[0]][axis] + s.vertices[tri[1]][axis] + s.vertices[tri[2]][axis];
  };
  const auto begin = order_.begin() + first, mid = begin + count / 2;
  std::nth_element(begin, mid, begin + count, [&](int32_t a, int32_t b) {
    const double ca = centroid(a), cb = centroid(b);
    return ca < cb || (ca == cb && a < b);
  });
  build(first, count / 2);
  const int32_t right = build(first + count / 2, count - count / 2);
  tree_[index].right = right;
  return index;
}

ToughnessField::ToughnessField(ToughnessFieldSettings settings) : settings_(std::move(settings)) {
  const auto triangles = static_cast<int32_t>(settings_.surface.triangles.size());
  if (triangles > 0) {
    order_.resize(static_cast<std::size_t>(triangles));
    for (int32_t t = 0; t < triangles; ++t) order_[static_cast<std::size_t>(t)] = t;
    tree_.reserve(2 * static_cast<std::size_t>(triangles));
    build(0, triangles);
  }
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

double ToughnessField::surfaceFactor(const Vec3& x) const {
  if (tree_.empty()) return 1.0;
  const SurfaceFactor& s = settings_.surface;
  double best = std::numeric_limits<double>::infinity();
  int32_t bestTriangle = -1;
  Vec3 bestWeights = Vec3::Zero();
  int32_t stack[128];  // the tree is balanced: depth about log2(triangles / 4)
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const TreeNode& node = tree_[static_cast<std::size_t>(stack[--top])];
    if (boxDistance2(x, node.lo, node.hi) > best) continue;
    if (node.right < 0) {
      for (int32_t k = node.first; k < node.first + node.count; ++k) {
        const int32_t t = order_[static_cast<std::size_t>(k)];
        const auto& tri = s.triangles[static_cast<std::size_t>(t)];
        const Vec3& a = s.vertices[tri[0]];
        const Vec3& b = s.vertices[tri[1]];
        const Vec3& c = s.vertices[tri[2]];
        const Vec3 w = closestPointOnTriangle(x, a, b, c).weights;
        const double d2 = (w[0] * a + w[1] * b + w[2] * c - x).squaredNorm();
        if (d2 < best || (d2 == best && t < bestTriangle)) {
          best = d2;
          bestTriangle = t;
          bestWeights = w;
        }
      }
      continue;
    }
    const auto self = static_cast<int32_t>(&node - tree_.data());
    stack[top++] = node.right;
    stack[top++] = self + 1;  // the left child, searched first
  }
  const auto& tri = s.triangles[static_cast<std::size_t>(bestTriangle)];
  return bestWeights[0] * s.factor[tri[0]] + bestWeights[1] * s.factor[tri[1]] + bestWeights[2] * s.factor[tri[2]];
}

double ToughnessField::polylineDistance(const WeakPolyline& p, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
    const Vec3& a = p.points[i];
    const Vec3 ab = p.points[i + 1] - a;
    const double length2 = ab.squaredNorm();  // > 0: the loader refuses repeated points
    const double t = length2 > 0 ? std::clamp((x - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - x).squaredNorm());
  }
  return std::sqrt(best);
}

double ToughnessField::factor(const Vec3& x) const {
  double f = wave_.empty() ? 1.0 : std::exp(logSpread_ * gaussian(x) - 0.5 * logSpread_ * logSpread_);
  for (const WeakPlane& p : settings_.weakPlanes)
    if (std::abs(p.normal.dot(x - p.point)) <= 0.5 * p.width) f *= p.factor;
  for (const WeakPolyline& p : settings_.weakPolylines)
    if (polylineDistance(p, x) <= 0.5 * p.width) f *= p.factor;
  for (const FactorBox& b : settings_.boxes)
    if ((x.array() >= b.min.array()).all() && (x.array() <= b.max.array()).all()) {
      f *= b.factor;
      break;  // the first box listed wins
    }
  return tree_.empty() ? f : f * surfaceFactor(x);
}

}  // namespace fracture::sim
