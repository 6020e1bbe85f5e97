#include "collide/kuhn_tets.hpp"

namespace fracture::collide {

const KuhnTets& kuhnTets() {
  static const KuhnTets k = [] {
    KuhnTets out;
    const int paths[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
    const auto corner = [](int c) { return Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1); };
    for (int t = 0; t < 6; ++t) {
      const int ids[4] = {0, paths[t][0], paths[t][1], 7};
      unsigned mask = 0;
      for (int f = 0; f < 4; ++f) {  // face f: the three ids other than ids[f]
        for (int axis = 0; axis < 3; ++axis) {
          int ones = 0;
          for (int i = 0; i < 4; ++i)
            if (i != f) ones += (ids[i] >> axis) & 1;
          if (ones == 0 || ones == 3) mask |= 1u << f;
        }
        out.corners[t][f] = corner(ids[f]);
      }
      out.surfaceMask[t] = mask;
    }
    return out;
  }();
  return k;
}

}  // namespace fracture::collide
