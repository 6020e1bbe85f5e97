#pragma once
// A toughness that varies through a body (the paper's future work: materials that vary),
// as a factor on each node's threshold tau_n (fracture_threshold.hpp), evaluated at the
// node's material (rest) position, so a split's two copies of a node keep the same value:
//  - random: a lognormal factor with mean 1 and coefficient of variation `spread`,
//    spatially correlated over `correlation_length` (covariance of its logarithm
//    exp(-r^2 / (2 l^2))), drawn from `seed`: the same seed gives the same bits;
//  - weak planes: within width / 2 of a plane the factor is multiplied by `factor` (a
//    scored pane, a mortar joint);
//  - weak polylines: within width / 2 of a polyline (a score line that bends) the factor
//    is multiplied by `factor`, as for a plane; the distance is to the nearest segment
//    in 3-D, so the band is a chain of capsules, round at the ends and at the outer side
//    of each corner, and a point near two segments is weakened once, not twice;
//  - boxes: axis-aligned boxes, each with a factor; inside several, the first listed
//    wins (as a body's `regions:`), outside all the factor is 1;
//  - a surface factor: a triangle surface with a factor at each vertex (an artist's
//    painted mask, read from a PLY vertex property); a node takes the vertex factors
//    interpolated (barycentric) at the point of the surface closest to it, so the factor
//    is continuous across the surface's edges and a node off the surface takes the
//    value of its foot point. Ties in distance go to the lower triangle index, so the
//    value does not depend on how the search tree is built or traversed.
// The parts multiply. All positions are in the material frame (the world frame at t = 0).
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
#include <array>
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

struct WeakPolyline {
  std::vector<Vec3> points;  // m, at least 2, consecutive ones distinct
  double width = 0;          // m: the band of points within width / 2 of a segment
  double factor = 1;         // multiplies the toughness inside the band
};

struct FactorBox {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();  // m, corners (boundary inside)
  double factor = 1;                            // > 0
};

struct SurfaceFactor {
  std::vector<Vec3> vertices;                     // m
  std::vector<std::array<int32_t, 3>> triangles;  // indices into vertices, none degenerate
  std::vector<double> factor;                     // per vertex, > 0
};

struct ToughnessFieldSettings {
  double spread = 0;             // coefficient of variation of the random factor (0: none)
  double correlationLength = 0;  // l, m
  std::uint64_t seed = 1;
  std::vector<WeakPlane> weakPlanes;
  std::vector<WeakPolyline> weakPolylines;
  std::vector<FactorBox> boxes;  // the first containing a point gives its factor
  SurfaceFactor surface;         // no triangles: none
};

class ToughnessField {
public:
  static constexpr int kModes = 256;
  explicit ToughnessField(ToughnessFieldSettings settings);
  // The factor at material position x: > 0.
  double factor(const Vec3& x) const;
  // The standard Gaussian part g(x) of the random factor (0 without one).
  double gaussian(const Vec3& x) const;
  // The surface's factor at x: interpolated at x's closest surface point (1 without one).
  double surfaceFactor(const Vec3& x) const;
  // The distance from x to polyline p's nearest segment, m.
  static double polylineDistance(const WeakPolyline& p, const Vec3& x);
  const ToughnessFieldSettings& settings() const { return settings_; }

private:
  ToughnessFieldSettings settings_;
  std::vector<Vec3> wave_;      // k_i, 1/m
  std::vector<double> phase_;   // phi_i
  double logSpread_ = 0;        // s
  // A bounding-volume tree over the surface's triangles for the closest-point search:
  // node i covers triangles order_[first, first + count) (a leaf) or has children
  // left = i + 1 and right.
  struct TreeNode {
    Vec3 lo, hi;
    int32_t right = -1, first = 0, count = 0;
  };
  std::vector<TreeNode> tree_;
  std::vector<int32_t> order_;
  int32_t build(int32_t first, int32_t count);
};

}  // namespace fracture::sim
