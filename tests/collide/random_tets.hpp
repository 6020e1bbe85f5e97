#pragma once
// Reproducible random tetrahedra and independent reference computations for the contact
// kernel tests. Everything here is deliberately naive and shares no code with collide/.
#include "collide/tet_geometry.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace fracture::collide::testing {

/// std::mt19937_64 is fully specified by the standard; the distributions are not, so
/// uniforms are made by hand to keep every platform on the same numbers.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  Eigen::Vector3d point(double half_width) {
    return {uniform(-half_width, half_width), uniform(-half_width, half_width),
            uniform(-half_width, half_width)};
  }
  Eigen::Matrix3d rotation() {
    Eigen::Quaterniond q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    q.normalize();
    return q.toRotationMatrix();
  }
  /// A uniform point of the tet: Dirichlet(1,1,1,1) barycentric weights.
  Eigen::Vector3d pointIn(const Tet& tet) {
    double e[4], sum = 0.0;
    for (double& x : e) {
      x = -std::log(1.0 - uniform());
      sum += x;
    }
    return (e[0] * tet[0] + e[1] * tet[1] + e[2] * tet[2] + e[3] * tet[3]) / sum;
  }

 private:
  std::mt19937_64 engine_;
};

inline double naiveVolume(const Tet& t) {
  const Eigen::Matrix3d m = (Eigen::Matrix3d() << t[1] - t[0], t[2] - t[0], t[3] - t[0]).finished();
  return std::abs(m.determinant()) / 6.0;
}

/// Inside test by the signs of the four sub-tet determinants (independent of tetPlanes).
inline bool naiveInside(const Tet& t, const Eigen::Vector3d& x) {
  const auto det = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d) {
    return (Eigen::Matrix3d() << b - a, c - a, d - a).finished().determinant();
  };
  const double whole = det(t[0], t[1], t[2], t[3]);
  const double d0 = det(x, t[1], t[2], t[3]), d1 = det(t[0], x, t[2], t[3]);
  const double d2 = det(t[0], t[1], x, t[3]), d3 = det(t[0], t[1], t[2], x);
  if (whole > 0) return d0 > 0 && d1 > 0 && d2 > 0 && d3 > 0;
  return d0 < 0 && d1 < 0 && d2 < 0 && d3 < 0;
}

/// Largest edge length over the tet.
inline double longestEdge(const Tet& t) {
  double longest = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) longest = std::max(longest, (t[i] - t[j]).norm());
  return longest;
}

/// A random tet with vertices within `half_width` of `centre`, rejected until its volume
/// is at least 2% of its longest edge cubed (a regular tet has 11.8%), so no test rests on
/// a sliver's conditioning.
inline Tet randomTet(Random& random, const Eigen::Vector3d& centre, double half_width) {
  for (;;) {
    Tet t;
    for (auto& p : t) p = centre + random.point(half_width);
    const double edge = longestEdge(t);
    if (naiveVolume(t) >= 0.02 * edge * edge * edge) return t;
  }
}

inline Tet unitRightTet() {
  return {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0),
          Eigen::Vector3d(0, 0, 1)};
}

inline Tet transformed(const Tet& t, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift) {
  Tet out;
  for (int i = 0; i < 4; ++i) out[i] = rotation * t[i] + shift;
  return out;
}

inline Tet translated(const Tet& t, const Eigen::Vector3d& shift) {
  return transformed(t, Eigen::Matrix3d::Identity(), shift);
}

/// Same tet with the opposite vertex order (the other orientation).
inline Tet flipped(const Tet& t) { return {t[0], t[2], t[1], t[3]}; }

struct TetPair {
  Tet a, b;
};

/// Random pairs guaranteed to overlap with positive volume: one tet's vertex mean lies
/// inside the other (checked by the naive determinant test, not by the code under test).
inline std::vector<TetPair> overlappingPairs(int count, std::uint64_t seed) {
  Random random(seed);
  std::vector<TetPair> pairs;
  while (static_cast<int>(pairs.size()) < count) {
    TetPair p{randomTet(random, Eigen::Vector3d::Zero(), 1.0), randomTet(random, random.point(0.6), 1.0)};
    const auto mean = [](const Tet& t) { return Eigen::Vector3d((t[0] + t[1] + t[2] + t[3]) / 4); };
    if (naiveInside(p.b, mean(p.a)) || naiveInside(p.a, mean(p.b))) pairs.push_back(p);
  }
  return pairs;
}

}  // namespace fracture::collide::testing
