// The sphere as 320 tets (collide/sphere_tets.hpp): their union has the sphere's volume
// and its surface stays within a small band around the sphere.
#include "collide/sphere_tets.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace fracture::collide {
namespace {

TEST(SphereTets, TheirUnionHasTheSphereVolumeAndHugsItsSurface) {
  const SphereTets& s = sphereTets();
  ASSERT_EQ(s.corners.size(), 320u);
  double volume = 0, inner = INFINITY, outer = 0;
  for (const auto& t : s.corners) {
    EXPECT_EQ(t[0], Eigen::Vector3d::Zero());
    const Eigen::Vector3d n = (t[2] - t[1]).cross(t[3] - t[1]);
    volume += std::abs(t[1].dot(t[2].cross(t[3]))) / 6;
    inner = std::min(inner, std::abs(t[1].dot(n.normalized())));  // face plane's distance
    for (int i = 1; i < 4; ++i) outer = std::max(outer, t[i].norm());
  }
  // Equal volume by construction: rounding of 320 terms, 1e-13.
  EXPECT_NEAR(volume, 4 * std::numbers::pi / 3, 1e-13);
  // The band: a face of edge a on the unit sphere sinks a^2 / 6 below it at its centre
  // (0.017 for the longest edges, 0.32); equal volume moves every vertex out by a part of
  // that. Measured: vertices at 1.0115, the nearest face plane at 0.9936.
  EXPECT_NEAR(outer, s.scale, 1e-15);
  EXPECT_GT(s.scale, 1.0);
  EXPECT_LT(s.scale, 1.0125);
  EXPECT_GT(inner, 0.993);
  EXPECT_LT(inner, 1.0);
}

}  // namespace
}  // namespace fracture::collide
