// Tests of the per-element preparation and the early-outs of the tet-tet intersection
// (collide/tet_intersection.hpp: prepareTet, boxesApart, separatedBy, edgeSeparation), which the fragment
// contact's narrow phase runs before, or instead of, the clipping. They must never drop a
// pair that overlaps, and the prepared path must give the same bits as the plain one.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <vector>

#include "collide/overlap_volume.hpp"
#include "collide/random_tets.hpp"
#include "collide/tet_intersection.hpp"

namespace fracture::collide {
namespace {

using Eigen::Vector3d;
using testing::naiveInside;
using testing::Random;
using testing::randomTet;
using testing::transformed;
using testing::unitRightTet;

struct Case {
  Tet a, b;
};

// Random pairs near each other (overlapping or not), and the configurations where a
// rounding slip would show: faces shared from either side, edge and vertex contacts,
// one tet inside another touching its faces, slivers, a copy turned by 1e-11 rad, all
// under random rigid motions, near the origin and 1000 tet sizes away from it.
std::vector<Case> cases() {
  std::vector<Case> out;
  Random random(2718);
  for (int i = 0; i < 10000; ++i)
    out.push_back({randomTet(random, Vector3d::Zero(), 1.0), randomTet(random, random.point(1.5), 1.0)});
  const Tet t = unitRightTet();
  const Tet mirror = {Vector3d(2.0 / 3, 2.0 / 3, 2.0 / 3), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)};
  const Tet edge_only = {Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(-1, 0, 0), Vector3d(0, -1, 0)};
  const Tet vertex_only = {Vector3d(0, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, -1, 0), Vector3d(0, 0, -1)};
  const Tet face_part = {Vector3d(0.1, 0.1, 0), Vector3d(0.5, 0.1, 0), Vector3d(0.1, 0.5, 0), Vector3d(0.2, 0.2, -0.7)};
  const Tet inside = {Vector3d(0, 0, 0), Vector3d(0.5, 0, 0), Vector3d(0, 0.5, 0), Vector3d(0.1, 0.1, 0.1)};
  const Tet sliver = {Vector3d(0.1, 0.1, 0.1), Vector3d(0.6, 0.1, 0.1), Vector3d(0.1, 0.6, 0.1),
                      Vector3d(0.3, 0.3, 0.1 + 1e-9)};
  const Tet through = {Vector3d(-0.5, 0.2, 0.2), Vector3d(1.5, 0.2, 0.2), Vector3d(0.2, 0.25, 0.2),
                       Vector3d(0.2, 0.2, 0.2 + 1e-7)};
  const Tet turned = transformed(t, Eigen::AngleAxisd(1e-11, Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
                                 Vector3d::Zero());
  for (const Tet& b : {mirror, edge_only, vertex_only, face_part, inside, sliver, through, turned, t})
    for (int k = 0; k < 40; ++k) {
      const Eigen::Matrix3d r = k == 0 ? Eigen::Matrix3d::Identity() : random.rotation();
      const Vector3d shift = k % 2 ? random.point(1000.0) : random.point(1.0);
      const Tet a = transformed(t, r, shift), bb = transformed(b, r, shift);
      out.push_back({a, bb});
      out.push_back({bb, a});
    }
  return out;
}

bool sameBits(const TetIntersection& x, const TetIntersection& y) {
  if (x.relation != y.relation || x.count != y.count || x.overflow != y.overflow || x.separation != y.separation)
    return false;
  if (std::memcmp(x.origin.data(), y.origin.data(), sizeof(double) * 3) != 0 || x.length_scale != y.length_scale)
    return false;
  for (int i = 0; i < x.count; ++i) {
    const IntersectionPolygon &p = x.polygon[i], &q = y.polygon[i];
    if (p.count != q.count || p.source != q.source || p.face != q.face) return false;
    for (int k = 0; k < p.count; ++k)
      if (std::memcmp(p.vertex[k].data(), q.vertex[k].data(), sizeof(double) * 3) != 0) return false;
  }
  return true;
}

TEST(PreparedTets, SameBitsAsIntersectingOnTheSpot) {
  for (const Case& c : cases()) {
    const TetIntersection plain = intersectTets(c.a, c.b);
    const TetIntersection prepared = intersectTets(prepareTet(c.a), prepareTet(c.b));
    ASSERT_TRUE(sameBits(plain, prepared));
  }
}

// Every early-out, tried in any state (a stale separation from another pair), says
// "apart" only where intersectTets finds no overlap: the clipped volume is zero.
TEST(PreparedTets, NoEarlyOutDropsAnOverlap) {
  int overlapping = 0, claims = 0;
  for (const Case& c : cases()) {
    const PreparedTet a = prepareTet(c.a), b = prepareTet(c.b);
    const double volume = overlapVolume(c.a, c.b).volume;
    overlapping += volume > 0;
    const bool apart = intersectTets(a, b).relation == TetRelation::Separated;
    if (boxesApart(a, b)) {
      ++claims;
      ASSERT_TRUE(apart);
      ASSERT_EQ(volume, 0.0);
    }
    for (int s = kNotSeparated; s <= kSeparatedByPlaneOfB + 3; ++s)
      if (separatedBy(a, b, s)) {
        ++claims;
        ASSERT_TRUE(apart) << "test " << s;
        ASSERT_EQ(volume, 0.0) << "test " << s;
      }
  }
  // The cases exercise both sides (counts from this seed: not tuned, only not empty).
  EXPECT_GT(overlapping, 1000);
  EXPECT_GT(claims, 1000);
}

// Independently of the clipping: pairs with a point strictly inside both tets (a random
// point of one that the naive determinant test puts inside the other) are never
// reported apart by any early-out.
TEST(PreparedTets, PairsWithACommonInteriorPointAreNeverApart) {
  int checked = 0;
  Random random(99);
  for (const Case& c : cases()) {
    bool common = false;
    for (int k = 0; k < 64 && !common; ++k) common = naiveInside(c.b, random.pointIn(c.a));
    if (!common) continue;
    ++checked;
    const PreparedTet a = prepareTet(c.a), b = prepareTet(c.b);
    EXPECT_FALSE(boxesApart(a, b));
    for (int s = kNotSeparated; s <= kSeparatedByPlaneOfB + 3; ++s) ASSERT_FALSE(separatedBy(a, b, s)) << s;
  }
  EXPECT_GT(checked, 1000);
}

// The test intersectTets names as the one that separated a pair confirms it on its own,
// so the narrow phase's next step can stop there; every separated pair of non-degenerate
// tets names one.
TEST(PreparedTets, TheNamedSeparationConfirmsItself) {
  int named = 0;
  for (const Case& c : cases()) {
    const PreparedTet a = prepareTet(c.a), b = prepareTet(c.b);
    const TetIntersection inter = intersectTets(a, b);
    if (inter.relation != TetRelation::Separated) {
      EXPECT_EQ(inter.separation, kNotSeparated);
      continue;
    }
    ASSERT_NE(inter.separation, kNotSeparated);
    ASSERT_TRUE(separatedBy(a, b, inter.separation));
    ++named;
  }
  EXPECT_GT(named, 1000);
}

// The edge axis k's unit direction (world) from A towards B, and the gap along it.
Vector3d edgeDirection(const Tet& a, const Tet& b, int k, double* gap) {
  const int i = k / 6, j = k % 6;
  const Vector3d n = (a[kTetEdges[i][1]] - a[kTetEdges[i][0]]).cross(b[kTetEdges[j][1]] - b[kTetEdges[j][0]]).normalized();
  double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
  for (int v = 0; v < 4; ++v) {
    a_lo = std::min(a_lo, n.dot(a[v]));
    a_hi = std::max(a_hi, n.dot(a[v]));
    b_lo = std::min(b_lo, n.dot(b[v]));
    b_hi = std::max(b_hi, n.dot(b[v]));
  }
  *gap = std::max(b_lo - a_hi, a_lo - b_hi);
  return b_lo - a_hi >= a_lo - b_hi ? n : Vector3d(-n);
}

// A pair the edge axes call apart has no volume by the clip (brute force: the whole
// intersection built and summed), the clip leaves no polygon at all, intersectTets with
// the axes says Separated by that axis, and separatedBy and separationGap confirm it.
// Many of these pairs no box or face test separates (those the narrow phase used to clip).
TEST(EdgeAxes, PairsTheyCallApartHaveNoVolume) {
  int claims = 0, onlyByEdges = 0, overlapping = 0;
  for (const Case& c : cases()) {
    const PreparedTet a = prepareTet(c.a), b = prepareTet(c.b);
    const double volume = overlapVolume(c.a, c.b).volume;
    overlapping += volume > 0;
    // Trying the axes never changes a volume.
    ASSERT_EQ(overlapMoments(intersectTets(a, b, EdgeAxes::Try), c.a, c.b).volume, volume);
    const std::int8_t e = edgeSeparation(a, b);
    if (e == kNotSeparated) continue;
    ++claims;
    ASSERT_GE(e, kSeparatedByEdges);
    ASSERT_LE(e, kLastSeparation);
    ASSERT_EQ(volume, 0.0);
    const TetIntersection plain = intersectTets(a, b);
    if (plain.relation != TetRelation::Separated) {
      ++onlyByEdges;
      ASSERT_EQ(plain.count, 0);  // no vertex of the clip survived
      const TetIntersection tried = intersectTets(a, b, EdgeAxes::Try);
      ASSERT_EQ(tried.relation, TetRelation::Separated);
      ASSERT_EQ(tried.separation, e);
    }
    ASSERT_TRUE(separatedBy(a, b, e));
    ASSERT_GT(separationGap(a, b, e), 0.0);
  }
  // Counts from this seed (not tuned, only not empty).
  std::printf("edge axes: %d pairs called apart, %d of them by no box or face test\n", claims, onlyByEdges);
  EXPECT_GT(claims, 1000);
  EXPECT_GT(onlyByEdges, 100);
  EXPECT_GT(overlapping, 1000);
}

// The adversarial motion: B slides straight at A along the edge axis that found them
// apart, by fractions of the gap up to just past it. Whenever the axes still say apart,
// the clipped volume is exactly zero; slides just past the gap do overlap (else the test
// would not reach the edge).
TEST(EdgeAxes, NoPairClosingStraightInIsCalledApartWithVolume) {
  int apart = 0, overlapAfter = 0;
  for (const Case& c : cases()) {
    const std::int8_t e = edgeSeparation(prepareTet(c.a), prepareTet(c.b));
    if (e == kNotSeparated) continue;
    double gap = 0;
    const Vector3d towards = -edgeDirection(c.a, c.b, e - kSeparatedByEdges, &gap);
    for (double f : {0.5, 0.9, 0.999, 0.999999, 1 - 1e-9, 1 - 1e-12, 1.0, 1 + 1e-9, 1.01}) {
      const Tet moved = testing::translated(c.b, f * gap * towards);
      const double volume = overlapVolume(c.a, moved).volume;
      overlapAfter += volume > 0;
      if (edgeSeparation(prepareTet(c.a), prepareTet(moved)) == kNotSeparated) continue;
      ++apart;
      ASSERT_EQ(volume, 0.0) << "slide " << f;
    }
  }
  std::printf("edge axes, closing straight in: %d slides called apart, %d overlap\n", apart, overlapAfter);
  EXPECT_GT(apart, 1000);
  EXPECT_GT(overlapAfter, 100);
}

// Pairs with a common interior point are never apart along an edge axis.
TEST(EdgeAxes, PairsWithACommonInteriorPointAreNeverApart) {
  int checked = 0;
  Random random(99);
  for (const Case& c : cases()) {
    bool common = false;
    for (int k = 0; k < 64 && !common; ++k) common = naiveInside(c.b, random.pointIn(c.a));
    if (!common) continue;
    ++checked;
    const PreparedTet a = prepareTet(c.a), b = prepareTet(c.b);
    ASSERT_EQ(edgeSeparation(a, b), kNotSeparated);
    for (int s = kSeparatedByEdges; s <= kLastSeparation; ++s) ASSERT_FALSE(separatedBy(a, b, s)) << s;
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
}  // namespace fracture::collide
