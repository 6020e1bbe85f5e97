#include "collide/sphere_tets.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace fracture::collide {

const SphereTets& sphereTets() {
  static const SphereTets s = [] {
    // The icosahedron (vertices on the unit sphere), each triangle cut into four twice.
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<Eigen::Vector3d> v;
    const double ico[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                               {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
    for (const auto& p : ico) v.push_back(Eigen::Vector3d(p[0], p[1], p[2]).normalized());
    std::vector<std::array<int, 3>> tri = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                           {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                           {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                           {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (int level = 0; level < 2; ++level) {
      std::map<std::pair<int, int>, int> mid;
      const auto middle = [&](int a, int b) {
        auto [it, fresh] = mid.emplace(std::minmax(a, b), static_cast<int>(v.size()));
        if (fresh) v.push_back((v[a] + v[b]).normalized());
        return it->second;
      };
      std::vector<std::array<int, 3>> finer;
      for (const auto& f : tri) {
        const int ab = middle(f[0], f[1]), bc = middle(f[1], f[2]), ca = middle(f[2], f[0]);
        finer.push_back({f[0], ab, ca});
        finer.push_back({f[1], bc, ab});
        finer.push_back({f[2], ca, bc});
        finer.push_back({ab, bc, ca});
      }
      tri = std::move(finer);
    }
    SphereTets out;
    double volume = 0;
    for (const auto& f : tri) {
      out.corners.push_back({Eigen::Vector3d::Zero(), v[f[0]], v[f[1]], v[f[2]]});
      volume += std::abs(v[f[0]].dot(v[f[1]].cross(v[f[2]]))) / 6;
    }
    // Equal volume: scale^3 volume = 4 pi / 3.
    out.scale = std::cbrt(4 * std::numbers::pi / 3 / volume);
    for (auto& c : out.corners) {
      const Eigen::Vector3d w = (c[1] + c[2] + c[3]).normalized();
      double cosBeta = 1;
      for (int i = 1; i < 4; ++i) cosBeta = std::min(cosBeta, w.dot(c[i]));  // unit vertices
      out.axis.push_back(w);
      out.cosHalfAngle.push_back(cosBeta);
      out.sinHalfAngle.push_back(std::sqrt(std::max(0.0, 1 - cosBeta * cosBeta)));
      for (int i = 1; i < 4; ++i) c[i] *= out.scale;
    }
    return out;
  }();
  return s;
}

}  // namespace fracture::collide
