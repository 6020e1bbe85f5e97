// Gap certificates (collide/gap_certificate.hpp) and the two bounds they rest on
// (collide/tet_intersection.hpp: separationGap, snapInflation): a pair a certificate
// calls apart must have exactly zero clipped volume, however its nodes moved within the
// displacements counted, including the motions that close the gap as far as the
// certificate allows.
#include "collide/gap_certificate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "collide/overlap_volume.hpp"
#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using Eigen::Vector3d;
using testing::Random;
using testing::randomTet;
using testing::transformed;
using testing::translated;

// One element's reach as TetContact takes it: its four corners (nodes 0..3) now, and
// where they were when the candidate list was built.
ElementReach reachOf(const Tet& now, const Tet& reference) {
  const std::vector<sim::Vec3> x(now.begin(), now.end()), x0(reference.begin(), reference.end());
  return elementReach(x, x0, sim::Tet{0, 1, 2, 3});
}

// The unit direction (world) along which test `s` measured the gap from A towards B, and
// whether it is B that lies on the far side (for a plane of B, A is on the far side).
Vector3d gapDirection(const PreparedTet& a, const PreparedTet& b, int s) {
  if (s == kSeparatedByBoxes) {
    const Vector3d gap = (b.lo - a.hi).cwiseMax(a.lo - b.hi);
    int k;
    gap.maxCoeff(&k);
    Vector3d d = Vector3d::Zero();
    d[k] = (b.lo - a.hi)[k] >= (a.lo - b.hi)[k] ? 1.0 : -1.0;
    return d;
  }
  if (s < kSeparatedByPlaneOfB) return a.planes.normal[s - kSeparatedByPlaneOfA];
  return -tetPlanes(b.world).normal[s - kSeparatedByPlaneOfB];  // B's outward normal, from B to A
}

struct Pair {
  Tet a, b;
};

// Pairs near each other, apart or not, near the origin and 1000 sizes away, with slivers.
std::vector<Pair> pairs() {
  std::vector<Pair> out;
  Random random(31415);
  for (int i = 0; i < 6000; ++i) {
    const Vector3d far = i % 3 == 0 ? random.point(1000.0) : Vector3d::Zero();
    Tet a = randomTet(random, far, 1.0), b = randomTet(random, far + random.point(1.8), 1.0);
    if (i % 7 == 0) b[3] = (b[0] + b[1] + b[2]) / 3 + 1e-9 * (b[3] - b[0]);  // a sliver
    out.push_back({a, b});
  }
  return out;
}

TEST(SeparationGap, NeverExceedsTheDistanceBetweenTheTets) {
  Random random(7);
  int positive = 0;
  for (const Pair& p : pairs()) {
    const PreparedTet a = prepareTet(p.a), b = prepareTet(p.b);
    for (int s = kSeparatedByBoxes; s <= kSeparatedByPlaneOfB + 3; ++s) {
      const double gap = separationGap(a, b, s);
      if (!(gap > 0)) continue;
      ++positive;
      // A positive gap is a separation: the test says so and nothing overlaps.
      ASSERT_TRUE(separatedBy(a, b, s)) << s;
      ASSERT_EQ(overlapVolume(p.a, p.b).volume, 0.0);
      // No two points, one of each tet, are closer than the gap (up to rounding: 1e-12
      // of the coordinates' size, which reaches 1000 here).
      const double rounding = 1e-12 * (1 + p.a[0].norm());
      for (int k = 0; k < 32; ++k) {
        const Vector3d x = k < 4 ? p.a[k] : random.pointIn(p.a);
        const Vector3d y = k < 4 ? p.b[(k + 1) % 4] : random.pointIn(p.b);
        ASSERT_GE((x - y).norm(), gap - rounding) << s;
      }
    }
  }
  EXPECT_GT(positive, 5000);  // both kinds of test gave gaps (count from this seed)
}

TEST(SeparationGap, IsTheExactRoomAlongTheTestsDirection) {
  // Two unit right tets 0.25 apart along x: the box gap is 0.25.
  const Tet a = testing::unitRightTet();
  const Tet b = translated(testing::unitRightTet(), Vector3d(1.25, 0, 0));
  const PreparedTet pa = prepareTet(a), pb = prepareTet(b);
  EXPECT_DOUBLE_EQ(separationGap(pa, pb, kSeparatedByBoxes), 0.25);
  EXPECT_EQ(separationGap(pa, pb, kNotSeparated), -std::numeric_limits<double>::infinity());
  // Face 0 of the unit right tet (opposite the origin) is x + y + z = 1, unit normal
  // (1,1,1)/sqrt(3); B's nearest vertex (1.25, 0, 0) lies 0.25 / sqrt(3) beyond it.
  EXPECT_NEAR(separationGap(pa, pb, kSeparatedByPlaneOfA + 0), 0.25 / std::sqrt(3.0), 1e-15);
}

TEST(SnapInflation, BoundsLongestEdgeOverInradius) {
  Random random(5);
  for (int i = 0; i < 20000; ++i) {
    Tet t = randomTet(random, random.point(10.0), 1.0);
    if (i % 2) t[3] = (t[0] + t[1]) / 2 + std::pow(10.0, -1 - i % 9) * (t[3] - t[2]);  // slivers down to 1e-9
    double area = 0, longest = 0;
    for (int f = 0; f < 4; ++f) {
      const auto v = kOutwardFaceVertices[f];
      area += 0.5 * (t[v[1]] - t[v[0]]).cross(t[v[2]] - t[v[0]]).norm();
    }
    longest = testing::longestEdge(t);
    const double inradius = 3 * testing::naiveVolume(t) / area;
    ASSERT_GE(snapInflation(prepareTet(t)), longest / inradius) << i;
  }
  Tet flat = testing::unitRightTet();
  flat[3] = Vector3d(0.3, 0.3, 0);
  EXPECT_EQ(snapInflation(prepareTet(flat)), std::numeric_limits<double>::infinity());
}

// The certificate made for a pair now (the reference: where it is now), and the pair
// after B moved by `shift` and A stayed: apart by the certificate or not.
bool apartAfter(const Pair& p, double gap, const Vector3d& shift, Tet* moved) {
  const PreparedTet a = prepareTet(p.a), b = prepareTet(p.b);
  const double length = (a.hi.cwiseMax(b.hi) - a.lo.cwiseMin(b.lo)).maxCoeff();
  const GapCertificate c = certify(gap, length, reachOf(p.a, p.a), reachOf(p.b, p.b));
  *moved = translated(p.b, shift);
  return stillApart(c, reachOf(p.a, p.a), reachOf(*moved, p.b));
}

// The adversarial motion: B slides straight at A along the direction the gap was
// measured in, by a fraction of the gap from half to just past all of it. Whenever the
// certificate still says apart, the clipped volume is exactly zero; and it must say apart
// for most slides short of the gap (else the test would be empty).
TEST(GapCertificate, NoSkippedPairHasVolumeWhenClosingStraightIn) {
  int skipped = 0, overlappingAfter = 0, tried = 0;
  for (const Pair& p : pairs()) {
    const PreparedTet a = prepareTet(p.a), b = prepareTet(p.b);
    for (int s = kSeparatedByBoxes; s <= kSeparatedByPlaneOfB + 3; ++s) {
      const double gap = separationGap(a, b, s);
      if (!(gap > 0)) continue;
      const Vector3d towards = -gapDirection(a, b, s);  // B's motion towards A
      for (double f : {0.5, 0.9, 0.999, 0.999999, 1 - 1e-9, 1 - 1e-12, 1.0, 1 + 1e-9, 1.01}) {
        ++tried;
        Tet moved;
        const bool apart = apartAfter(p, gap, f * gap * towards, &moved);
        const double volume = overlapVolume(p.a, moved).volume;
        overlappingAfter += volume > 0;
        if (!apart) continue;
        ++skipped;
        ASSERT_LT(f, 1.0);  // never past the room it measured
        ASSERT_EQ(volume, 0.0) << "test " << s << " slide " << f;
      }
    }
  }
  // Slides of 0.5 to 0.999999 of the gap skip (measured 37%, of at most 4 in 9); and
  // the cases sit at the edge: some slides just past the gap already overlap (measured
  // 866 of 143,800 slides, from this seed).
  std::printf("closing straight in: %d of %d slides skipped, %d overlap\n", skipped, tried, overlappingAfter);
  EXPECT_GT(skipped, tried / 3);
  EXPECT_GT(overlappingAfter, 500);
}

// Random rigid motions of both tets (turns about random points) and random corner
// jitter, several steps each; the reference is where they started, the certificate is
// made after the second step (so the displacement it was made at counts too): every
// pair still called apart has zero volume.
TEST(GapCertificate, NoSkippedPairHasVolumeUnderRandomMotion) {
  Random random(11);
  int skipped = 0, checked = 0;
  for (const Pair& p : pairs()) {
    Tet a = p.a, b = p.b;
    GapCertificate c;
    for (int step = 0; step < 10; ++step) {
      if (step == 2) {
        const PreparedTet a0 = prepareTet(a), b0 = prepareTet(b);
        const double gap = std::max(separationGap(a0, b0, kSeparatedByBoxes),
                                    std::max(separationGap(a0, b0, kSeparatedByPlaneOfA + step % 4),
                                             separationGap(a0, b0, kSeparatedByPlaneOfB + 1)));
        const double length = (a0.hi.cwiseMax(b0.hi) - a0.lo.cwiseMin(b0.lo)).maxCoeff();
        c = certify(gap, length, reachOf(a, p.a), reachOf(b, p.b));
        if (!(gap > 0)) break;
      }
      const double size = 0.1 * random.uniform(0.0, 0.4);
      auto move = [&](Tet& t) {
        const Eigen::Matrix3d r = Eigen::AngleAxisd(random.uniform(-0.2, 0.2), random.point(1.0).normalized())
                                      .toRotationMatrix();
        const Vector3d about = t[0] + random.point(1.0);
        Tet next = transformed(t, Eigen::Matrix3d::Identity(), -about);
        next = transformed(next, r, about + size * random.point(1.0));
        // Keep every corner's step at most `size` times a few: scale the motion back.
        double longest = 0;
        for (int i = 0; i < 4; ++i) longest = std::max(longest, (next[i] - t[i]).norm());
        const double scale = longest > size ? size / longest : 1.0;
        for (int i = 0; i < 4; ++i) t[i] += scale * (next[i] - t[i]) + 0.1 * size * random.point(1.0);
      };
      move(a);
      move(b);
      if (step < 2) continue;
      ++checked;
      if (!stillApart(c, reachOf(a, p.a), reachOf(b, p.b))) continue;
      ++skipped;
      ASSERT_EQ(overlapVolume(a, b).volume, 0.0) << "step " << step;
    }
  }
  std::printf("random motion: %d of %d steps skipped\n", skipped, checked);
  EXPECT_GT(skipped, checked / 4);
}

// The snapping's reach: a sliver B a hair beyond A's face is apart by a gap far below
// what its inflation allows, so the certificate must not call it apart even without any
// motion; a well-shaped tet at the same gap is.
TEST(GapCertificate, RespectsTheSnappingReachOfSlivers) {
  const Tet a = testing::unitRightTet();
  const Tet good = translated(testing::unitRightTet(), Vector3d(1 + 1e-6, 0, 0));
  Tet sliver = good;
  sliver[3] = (sliver[0] + sliver[1] + sliver[2]) / 3 + Vector3d(0, 0, 1e-11);
  for (const Tet* b : {&good, static_cast<const Tet*>(&sliver)}) {
    const PreparedTet pa = prepareTet(a), pb = prepareTet(*b);
    const double gap = separationGap(pa, pb, kSeparatedByBoxes);
    ASSERT_NEAR(gap, 1e-6, 1e-15);
    const double length = (pa.hi.cwiseMax(pb.hi) - pa.lo.cwiseMin(pb.lo)).maxCoeff();
    const GapCertificate c = certify(gap, length, reachOf(a, a), reachOf(*b, *b));
    EXPECT_EQ(stillApart(c, reachOf(a, a), reachOf(*b, *b)), b == &good);
  }
  // No gap, no certificate; a node without a reference position, no certificate.
  const GapCertificate none = certify(0.0, 1.0, reachOf(a, a), reachOf(a, a));
  EXPECT_FALSE(stillApart(none, reachOf(a, a), reachOf(a, a)));
  const std::vector<sim::Vec3> x(a.begin(), a.end()), partial(a.begin(), a.begin() + 3);
  EXPECT_EQ(elementReach(x, partial, sim::Tet{0, 1, 2, 3}).moved, std::numeric_limits<double>::infinity());
}

// NodePaths: between any two calls a node's path grows by at least its displacement
// (a random walk of steps from 1e-6 to 1, 300 calls), a node added later starts at 0,
// and fewer nodes start the paths afresh.
TEST(NodePaths, GrowByAtLeastEachDisplacementBetweenCalls) {
  Random random(3);
  std::vector<sim::Body> body(1);
  std::vector<sim::Vec3>& x = body[0].mesh.world;
  x.assign(6, sim::Vec3::Zero());
  NodePaths paths;
  EXPECT_FALSE(paths.update(body));  // the first call starts them
  std::vector<std::vector<sim::Vec3>> seen;
  std::vector<std::vector<double>> walked;
  for (int call = 0; call < 300; ++call) {
    for (sim::Vec3& p : x) p += std::pow(10.0, -6 + 6 * random.uniform(0.0, 1.0)) * random.point(1.0);
    if (call == 100) x.push_back(sim::Vec3(5, 5, 5));
    ASSERT_TRUE(paths.update(body));
    seen.push_back(x);
    walked.push_back(paths.of(0));
  }
  EXPECT_EQ(walked[100][6], 0.0);
  for (std::size_t n = 0; n < seen.size(); n += 7)
    for (std::size_t m = n + 1; m < seen.size(); m += 3)
      for (std::size_t i = 0; i < seen[n].size(); ++i)
        // Up to the sums' rounding, which the certificate's slack (1e-9 of the paths) covers.
        ASSERT_GE(walked[m][i] - walked[n][i] + 1e-9 * (walked[m][i] + walked[n][i]), (seen[m][i] - seen[n][i]).norm())
            << n << " " << m;
  x.pop_back();
  EXPECT_FALSE(paths.update(body));
  EXPECT_EQ(paths.of(0)[0], 0.0);
}

// The path bound, where the reference bound has no room: B first drifts sideways by
// three times the pair's gap (away from the reference the list was built at), is
// certified there, then slides straight at A by fractions of the gap. The reference
// bound alone never calls these apart; the path bound calls the short slides apart, and
// every pair it calls apart has exactly zero volume.
TEST(GapCertificate, PathBoundKeepsTheRoomOfAPairThatDriftedAndNeverSkipsAnOverlap) {
  Random random(17);
  int skipped = 0, byReference = 0, tried = 0;
  for (const Pair& p : pairs()) {
    const PreparedTet a0 = prepareTet(p.a), b0 = prepareTet(p.b);
    for (int s = kSeparatedByBoxes; s <= kSeparatedByPlaneOfB + 3; ++s) {
      const double gap = separationGap(a0, b0, s);
      if (!(gap > 0)) continue;
      const Vector3d towards = -gapDirection(a0, b0, s);
      Vector3d side = random.point(1.0).cross(towards);
      if (!(side.norm() > 1e-3)) continue;
      side = 3 * gap * side.normalized();
      // Nodes 0..3 A, 4..7 B, at the reference (where the list was built).
      std::vector<sim::Body> body(1);
      std::vector<sim::Vec3>& x = body[0].mesh.world;
      for (const Tet* t : {&p.a, &p.b}) x.insert(x.end(), t->begin(), t->end());
      const std::vector<sim::Vec3> reference = x;
      NodePaths paths;
      paths.update(body);
      for (int k = 4; k < 8; ++k) x[k] += side;  // the drift, in one step
      paths.update(body);
      const Tet drifted = translated(p.b, side);
      const PreparedTet b1 = prepareTet(drifted);
      const double gapNow = separationGap(a0, b1, s);
      if (!(gapNow > 0)) continue;
      const double length = (a0.hi.cwiseMax(b1.hi) - a0.lo.cwiseMin(b1.lo)).maxCoeff();
      const sim::Tet na{0, 1, 2, 3}, nb{4, 5, 6, 7};
      const GapCertificate c =
          certify(gapNow, length, elementReach(x, reference, na, paths.of(0)), elementReach(x, reference, nb, paths.of(0)));
      GapCertificate referenceOnly = c;
      referenceOnly.pathThreshold = -std::numeric_limits<double>::infinity();
      for (double f : {0.3, 0.5, 0.9, 0.999, 1 - 1e-9, 1.0, 1.01}) {
        ++tried;
        std::vector<sim::Body> later = body;
        NodePaths walk = paths;
        for (int k = 4; k < 8; ++k) later[0].mesh.world[k] += f * gapNow * towards;
        walk.update(later);
        const std::vector<sim::Vec3>& y = later[0].mesh.world;
        const ElementReach ra = elementReach(y, reference, na, walk.of(0)), rb = elementReach(y, reference, nb, walk.of(0));
        byReference += stillApart(referenceOnly, ra, rb);
        if (!stillApart(c, ra, rb)) continue;
        ++skipped;
        ASSERT_LT(f, 1.0);
        ASSERT_EQ(overlapVolume(p.a, translated(drifted, f * gapNow * towards)).volume, 0.0) << s << " " << f;
      }
    }
  }
  std::printf("drifted pairs: %d of %d slides skipped by the path bound, %d by the reference bound\n", skipped, tried,
              byReference);
  EXPECT_EQ(byReference, 0);
  EXPECT_GT(skipped, tried / 4);
}

}  // namespace
}  // namespace fracture::collide
