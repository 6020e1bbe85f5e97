// Tests of the tet-tet intersection and its moments (collide/overlap_volume.hpp).
#include "collide/overlap_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using testing::flipped;
using testing::naiveInside;
using testing::naiveVolume;
using testing::Random;
using testing::randomTet;
using testing::transformed;
using testing::translated;
using testing::unitRightTet;
using Eigen::Vector3d;

using testing::overlappingPairs;
using Pair = testing::TetPair;

// The unit right tet T = {x, y, z >= 0, x + y + z <= 1} and T + t e_x intersect in
// {x >= t, y >= 0, z >= 0, x + y + z <= 1}: T scaled by (1 - t) about (t, 0, 0), so
// volume (1 - t)^3 / 6 and centroid (t, 0, 0) + (1 - t)(1, 1, 1) / 4. Its faces from A are
// the slant (area (1-t)^2 sqrt(3)/2, normal (1,1,1)/sqrt(3)) and the shared planes y = 0,
// z = 0 (area (1-t)^2/2 each, normals -e_y, -e_z; coplanar and counted once, for A); the
// face from B is x = t (normal -e_x). So area_normal_a = (1-t)^2/2 e_x = -area_normal_b.
TEST(OverlapVolume, TranslatedCopyMatchesAnalyticCorner) {
  for (double t : {0.1, 0.25, 0.5, 0.9}) {
    const Tet a = unitRightTet(), b = translated(a, Vector3d(t, 0, 0));
    const TetOverlap o = overlapVolume(a, b);
    const double s = 1.0 - t;
    // A handful of rounded operations on O(1) numbers: 1e-14 is ~50 ulp.
    EXPECT_NEAR(o.volume, s * s * s / 6.0, 1e-14) << "t = " << t;
    EXPECT_NEAR((o.centroid - (Vector3d(t, 0, 0) + s * Vector3d(0.25, 0.25, 0.25))).norm(), 0.0, 1e-14);
    EXPECT_NEAR((o.area_normal_a - Vector3d(s * s / 2, 0, 0)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((o.area_normal_b + Vector3d(s * s / 2, 0, 0)).norm(), 0.0, 1e-14);
    // The force on A points to -x, away from B, which sits at larger x.
    EXPECT_NEAR((separatingDirection(o, a, b) - Vector3d(-1, 0, 0)).norm(), 0.0, 1e-14);

    const TetIntersection poly = intersectTets(a, b);
    int from_a = 0, from_b = 0;
    for (int p = 0; p < poly.count; ++p) (poly.polygon[p].source == FaceSource::A ? from_a : from_b)++;
    EXPECT_EQ(from_a, 3);  // slant, y = 0, z = 0 (shared planes go to A)
    EXPECT_EQ(from_b, 1);  // x = t
  }
}

// A big tet B with one face on the plane x + y + z = s and its apex far on the other side
// contains the corner {x + y + z <= s} of the unit tet A, and no more of it: the
// intersection is the corner tet, volume s^3/6, centroid s(1,1,1)/4. A contributes its
// three coordinate faces (area s^2/2, normals -e_k), B the slant (area s^2 sqrt(3)/2).
// No face planes coincide: this exercises the general clipping path.
TEST(OverlapVolume, CornerCutByLargeTetMatchesAnalytic) {
  const Vector3d u = Vector3d(1, -1, 0).normalized(), v = Vector3d(1, 1, -2).normalized();
  for (double s : {0.2, 0.55, 0.95}) {
    const Vector3d c = Vector3d::Constant(s / 3.0);
    const double r = 20.0;
    const Tet b = {c + r * u, c + r * (-0.5 * u + 0.866 * v), c + r * (-0.5 * u - 0.866 * v),
                   Vector3d(-10, -10, -10)};
    for (const Tet& bb : {b, flipped(b)}) {
      const TetOverlap o = overlapVolume(unitRightTet(), bb);
      // Clipping coordinates of size r = 20 loses ~20x more than O(1) data: 1e-13.
      EXPECT_NEAR(o.volume, s * s * s / 6.0, 1e-13) << "s = " << s;
      EXPECT_NEAR((o.centroid - Vector3d::Constant(s / 4.0)).norm(), 0.0, 1e-13);
      EXPECT_NEAR((o.area_normal_a + Vector3d::Constant(s * s / 2.0)).norm(), 0.0, 1e-13);
      EXPECT_NEAR((o.area_normal_b - Vector3d::Constant(s * s / 2.0)).norm(), 0.0, 1e-13);
    }
  }
}

// Monte Carlo reference: N points uniform in A; the fraction p inside B estimates
// |A n B| / |A| with standard error sqrt(p (1 - p) / N), and the mean of the inside points
// estimates the centroid with standard error sd / sqrt(hits) per coordinate. Each
// comparison allows 4 standard errors (a 6e-5 two-sided chance for a correct kernel; the
// seed is fixed, so the outcome is reproducible).
TEST(OverlapVolume, RandomPairsMatchMonteCarlo) {
  Random sampler(20261214);
  constexpr int kSamples = 200000;
  for (const Pair& p : overlappingPairs(12, 7)) {
    const TetOverlap o = overlapVolume(p.a, p.b);
    int hits = 0;
    Vector3d sum = Vector3d::Zero(), sum_sq = Vector3d::Zero();
    for (int k = 0; k < kSamples; ++k) {
      const Vector3d x = sampler.pointIn(p.a);
      if (!naiveInside(p.b, x)) continue;
      ++hits;
      sum += x;
      sum_sq += x.cwiseProduct(x);
    }
    ASSERT_GT(hits, 100);  // the pairs overlap by construction
    const double frac = static_cast<double>(hits) / kSamples;
    const double va = naiveVolume(p.a);
    const double volume_error = va * std::sqrt(frac * (1 - frac) / kSamples);
    EXPECT_NEAR(o.volume, va * frac, 4 * volume_error);
    const Vector3d mean = sum / hits;
    const Vector3d sd = (sum_sq / hits - mean.cwiseProduct(mean)).cwiseMax(0.0).cwiseSqrt();
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(o.centroid[d], mean[d], 4 * sd[d] / std::sqrt(hits) + 1e-12);
  }
}

TEST(OverlapVolume, ZeroForDisjointTets) {
  const Tet a = unitRightTet();
  // Far apart (bounding boxes), and boxes overlapping but a face plane separating.
  for (const Tet& b : {translated(a, Vector3d(3, 0, 0)), translated(a, Vector3d(0.6, 0.6, 0.6))}) {
    const TetOverlap o = overlapVolume(a, b);
    EXPECT_EQ(o.volume, 0.0);
    EXPECT_EQ(o.area_normal_a.norm(), 0.0);
    EXPECT_EQ(separatingDirection(o, a, b).norm(), 0.0);
  }
  // Separated only by an edge-edge axis: A's top edge lies along x at z = 0, B's bottom
  // edge along y at z = 0.01 above it; a rotation makes every box overlap, so only the
  // clipping can find the empty intersection.
  const Tet a_edge = {Vector3d(-1, 0, 0), Vector3d(1, 0, 0), Vector3d(0, -1, -1), Vector3d(0, 1, -1)};
  const Tet b_edge = {Vector3d(0, -1, 0.01), Vector3d(0, 1, 0.01), Vector3d(-1, 0, 1.01), Vector3d(1, 0, 1.01)};
  Random random(3);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Matrix3d r = random.rotation();
    const TetOverlap o = overlapVolume(transformed(a_edge, r, Vector3d::Zero()), transformed(b_edge, r, Vector3d::Zero()));
    EXPECT_EQ(o.volume, 0.0);
    EXPECT_EQ(o.area_normal_a.norm(), 0.0);
  }
}

TEST(OverlapVolume, ZeroForTouchingTets) {
  const Tet a = unitRightTet();
  Random random(11);
  // Sharing the face x + y + z = 1 from the other side (reflection through it), sharing
  // only an edge, only a vertex, and a face against part of a face; under random rigid
  // motions so the touching planes are not axis-aligned. Exactly zero: the tolerance
  // classifies the contact as touching, not as a rounding-sized overlap.
  const Tet mirror = {Vector3d(2.0 / 3, 2.0 / 3, 2.0 / 3), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)};
  const Tet edge_only = {Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(-1, 0, 0), Vector3d(0, -1, 0)};
  const Tet vertex_only = {Vector3d(0, 0, 0), Vector3d(-1, 0, 0), Vector3d(0, -1, 0), Vector3d(0, 0, -1)};
  const Tet face_part = {Vector3d(0.1, 0.1, 0), Vector3d(0.5, 0.1, 0), Vector3d(0.1, 0.5, 0), Vector3d(0.2, 0.2, -0.7)};
  for (const Tet& b : {mirror, edge_only, vertex_only, face_part}) {
    for (int k = 0; k < 10; ++k) {
      const Eigen::Matrix3d r = k == 0 ? Eigen::Matrix3d::Identity() : random.rotation();
      const Vector3d shift = random.point(5.0);
      const TetOverlap o = overlapVolume(transformed(a, r, shift), transformed(b, r, shift));
      EXPECT_EQ(o.volume, 0.0);
      EXPECT_EQ(o.area_normal_a.norm(), 0.0);
      EXPECT_TRUE(std::isfinite(o.centroid.norm()));
    }
  }
}

TEST(OverlapVolume, SymmetricInArguments) {
  for (const Pair& p : overlappingPairs(200, 21)) {
    const TetOverlap ab = overlapVolume(p.a, p.b), ba = overlapVolume(p.b, p.a);
    // Same polygons, summed in another order about another local origin: rounding of
    // O(1) sums, so 1e-12 relative is ~5000 ulp of margin.
    EXPECT_NEAR(ab.volume, ba.volume, 1e-12 * ab.volume);
    EXPECT_NEAR((ab.centroid - ba.centroid).norm(), 0.0, 1e-12 * testing::longestEdge(p.a));
    EXPECT_NEAR((ab.area_normal_a - ba.area_normal_b).norm(), 0.0, 1e-12 * ab.surface_area);
    EXPECT_NEAR((separatingDirection(ab, p.a, p.b) + separatingDirection(ba, p.b, p.a)).norm(), 0.0, 1e-12);
  }
}

TEST(OverlapVolume, IndependentOfVertexOrderAndOrientation) {
  for (const Pair& p : overlappingPairs(50, 5)) {
    const TetOverlap o = overlapVolume(p.a, p.b);
    const Tet a2 = {p.a[2], p.a[0], p.a[3], p.a[1]};
    const TetOverlap f = overlapVolume(flipped(a2), flipped(p.b));
    // Same set, other polygon order: rounding only (see SymmetricInArguments).
    EXPECT_NEAR(f.volume, o.volume, 1e-12 * o.volume);
    EXPECT_NEAR((f.centroid - o.centroid).norm(), 0.0, 1e-12);
    EXPECT_NEAR((f.area_normal_a - o.area_normal_a).norm(), 0.0, 1e-12 * o.surface_area);
  }
}

TEST(OverlapVolume, InvariantUnderRigidMotion) {
  Random random(99);
  for (const Pair& p : overlappingPairs(100, 31)) {
    const Eigen::Matrix3d r = random.rotation();
    const Vector3d shift = random.point(50.0);
    const TetOverlap o = overlapVolume(p.a, p.b);
    const TetOverlap m = overlapVolume(transformed(p.a, r, shift), transformed(p.b, r, shift));
    // Moving the inputs 50 m away rounds them by ~50 x 1e-16; the kernel works in a local
    // frame, so the results keep that precision: 1e-12 relative has a 100x margin.
    EXPECT_NEAR(m.volume, o.volume, 1e-12 * o.volume);
    EXPECT_NEAR((m.centroid - (r * o.centroid + shift)).norm(), 0.0, 1e-12 * (1 + shift.norm()));
    EXPECT_NEAR((m.area_normal_a - r * o.area_normal_a).norm(), 0.0, 1e-12 * o.surface_area);
  }
}

// Every tolerance is relative to the pair's size, so scaling both tets by s scales the
// volume by s^3, the centroid by s and the area normals by s^2, from millimetre tets to
// kilometre ones; touching stays exactly zero. Scaling by a power of two would be exact;
// 1e-3 and 1e3 round the inputs, so 1e-12 relative (rounding with margin).
TEST(OverlapVolume, ScalesWithTheTets) {
  for (double scale : {1e-3, 1e3}) {
    for (const Pair& p : overlappingPairs(50, 71)) {
      Tet a = p.a, b = p.b;
      for (int i = 0; i < 4; ++i) {
        a[i] *= scale;
        b[i] *= scale;
      }
      const TetOverlap o = overlapVolume(p.a, p.b), m = overlapVolume(a, b);
      EXPECT_NEAR(m.volume, o.volume * scale * scale * scale, 1e-12 * m.volume);
      EXPECT_NEAR((m.centroid - scale * o.centroid).norm(), 0.0, 1e-12 * scale);
      EXPECT_NEAR((m.area_normal_a - scale * scale * o.area_normal_a).norm(), 0.0, 1e-12 * m.surface_area);
    }
    const Tet a = unitRightTet();
    Tet mirror = {Vector3d(2.0 / 3, 2.0 / 3, 2.0 / 3), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)};
    Tet sa = a;
    for (int i = 0; i < 4; ++i) {
      sa[i] *= scale;
      mirror[i] *= scale;
    }
    EXPECT_EQ(overlapVolume(sa, mirror).volume, 0.0);
  }
}

TEST(OverlapVolume, OneInsideTheOtherGivesTheSmallerVolume) {
  Random random(17);
  for (int k = 0; k < 50; ++k) {
    const Tet big = randomTet(random, Vector3d::Zero(), 1.0);
    // A shrunken copy about an interior point, and a tet sharing three of big's vertices
    // with its fourth pulled inside (a shared face: coplanar planes of the same direction).
    const Vector3d c = random.pointIn(big);
    Tet small, shared = big;
    for (int i = 0; i < 4; ++i) small[i] = c + 0.3 * (big[i] - c);
    shared[k % 4] = random.pointIn(big);
    for (const Tet& inner : {small, shared}) {
      const double expected = naiveVolume(inner);
      for (const TetOverlap& o : {overlapVolume(big, inner), overlapVolume(inner, big)}) {
        // Summing 4 exact faces: rounding only, 1e-12 relative.
        EXPECT_NEAR(o.volume, expected, 1e-12 * expected);
        EXPECT_NEAR((o.centroid - vertexMean(inner)).norm(), 0.0, 1e-12);
        // A closed tet surface carries no direction: exactly zero by construction.
        EXPECT_EQ(o.area_normal_a.norm(), 0.0);
      }
    }
    // Contained: the direction falls back to the line between the vertex means.
    const TetOverlap o = overlapVolume(small, big);
    const Vector3d expected_dir = (vertexMean(small) - vertexMean(big)).normalized();
    if ((vertexMean(small) - vertexMean(big)).norm() > 1e-6) {
      EXPECT_NEAR((separatingDirection(o, small, big) - expected_dir).norm(), 0.0, 1e-12);
    }
  }
}

TEST(OverlapVolume, IdenticalAndNearlyParallelTetsStayFinite) {
  Random random(23);
  for (int k = 0; k < 50; ++k) {
    const Tet a = randomTet(random, Vector3d::Zero(), 1.0);
    const double va = naiveVolume(a);
    const double edge = testing::longestEdge(a);
    // Identical, shifted below the snapping tolerance, and shifted or rotated by tiny
    // amounts that make every face pair nearly parallel. Each differs from A by a layer
    // of thickness <= delta over A's surface, so |V - V_A| <= delta x area(A) <= delta x
    // 2 edge^2 (a tet's surface is below 2 edge^2), plus rounding.
    const Vector3d axis = random.point(1.0).normalized();
    for (double delta : {0.0, 1e-14, 1e-11, 1e-8, 1e-5}) {
      const Tet shifted = translated(a, delta * axis);
      const Eigen::Matrix3d r = Eigen::AngleAxisd(delta, axis).toRotationMatrix();
      const Vector3d c = vertexMean(a);
      const Tet turned = transformed(a, r, c - r * c);
      for (const Tet& b : {shifted, turned}) {
        const TetOverlap o = overlapVolume(a, b);
        const double bound = (delta * edge) * 2 * edge * edge + 1e-12 * va;
        EXPECT_TRUE(std::isfinite(o.volume) && std::isfinite(o.centroid.norm()) &&
                    std::isfinite(o.area_normal_a.norm()));
        EXPECT_NEAR(o.volume, va, bound) << "delta = " << delta;
        EXPECT_TRUE(separatingDirection(o, a, b).allFinite());
      }
    }
  }
}

// Divergence theorem on the closed polyhedron: the area-weighted normals of A's faces and
// of B's faces sum to zero. The clipped pieces of A and B meet along computed edges, so
// the polyhedron closes up to rounding of O(1) coordinates: 1e-10 of the surface area is
// a wide margin that a missing or double-counted face would still break by orders.
TEST(OverlapVolume, AreaNormalsOfATimesMinusB) {
  for (const Pair& p : overlappingPairs(500, 41)) {
    const TetOverlap o = overlapVolume(p.a, p.b);
    EXPECT_NEAR((o.area_normal_a + o.area_normal_b).norm(), 0.0, 1e-10 * o.surface_area);
  }
}

// Translating A by delta changes the overlap volume by area_normal_a . delta (A's faces
// inside B sweep that volume; B's faces, fixed, sweep none). A central difference with
// h = 1e-6 has truncation error O(h^2) (V is piecewise cubic in the shift; a pair whose
// combinatorics change within h would give O(h)) and rounding 1e-16 / h = 1e-10; 1e-6 of
// the surface area covers both, while a wrong sign or a missing face is off by O(1).
// This checks direction and magnitude of the normals independently of the divergence
// theorem.
TEST(OverlapVolume, AreaNormalIsTheVolumeGradient) {
  const double h = 1e-6;
  for (const Pair& p : overlappingPairs(100, 51)) {
    const TetOverlap o = overlapVolume(p.a, p.b);
    Vector3d gradient;
    for (int d = 0; d < 3; ++d) {
      const Vector3d e = h * Vector3d::Unit(d);
      gradient[d] = (overlapVolume(translated(p.a, e), p.b).volume -
                     overlapVolume(translated(p.a, -e), p.b).volume) / (2 * h);
    }
    EXPECT_NEAR((gradient - o.area_normal_a).norm(), 0.0, 1e-6 * o.surface_area);
    // So the force on A (along separatingDirection) decreases the overlap.
    EXPECT_LT(separatingDirection(o, p.a, p.b).dot(gradient), 0.0);
  }
}

// The six Kuhn tets {0, e_p, e_p + e_q, (1,1,1)} (p, q, r a permutation) tile the unit
// cube, sharing faces and the main diagonal: the degenerate contacts of a real mesh.
std::array<Tet, 6> kuhnTets() {
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::array<Tet, 6> tets;
  for (int k = 0; k < 6; ++k) {
    const Vector3d e1 = Vector3d::Unit(perms[k][0]), e2 = Vector3d::Unit(perms[k][1]);
    tets[k] = {Vector3d::Zero(), e1, e1 + e2, Vector3d::Ones()};
  }
  return tets;
}

// Partition of unity: for T inside the cube, sum_k |T n K_k| = |T| and sum_k |T n K_k| c_k
// = |T| c_T, whatever T's position relative to the internal faces. Tets touching, sharing
// and cutting the Kuhn faces, diagonal and vertices are all in the mix: T a Kuhn tet
// itself (coplanar faces, shared vertices), one perturbed by 1e-13 .. 1e-7, and random
// tets. Six overlaps of O(1) sums: 1e-12 relative is rounding with margin; the perturbed
// Kuhn tets stay inside the cube only up to their perturbation, so they get that bound.
TEST(OverlapVolume, KuhnPartitionOfTheCubeSumsToTheWhole) {
  const auto kuhn = kuhnTets();
  Random random(1234);
  std::vector<std::pair<Tet, double>> probes;  // tet, allowed absolute volume error
  for (const Tet& k : kuhn) probes.emplace_back(k, 1e-12);
  for (double delta : {1e-13, 1e-10, 1e-7}) {
    for (const Tet& k : kuhn) {
      Tet t = k;
      // Pull vertices inwards towards the cube centre, then jitter by delta: inside the
      // cube up to delta, so the partition misses at most delta x cube surface (6).
      for (auto& p : t) p = p + delta * (Vector3d::Constant(0.5) - p) + delta * random.point(1.0);
      probes.emplace_back(t, 12 * delta + 1e-12);
    }
  }
  for (int k = 0; k < 100; ++k) {
    Tet t;
    do {
      for (auto& p : t) p = Vector3d::Constant(0.5) + random.point(0.5);
    } while (naiveVolume(t) < 1e-3);
    probes.emplace_back(t, 1e-12);
  }
  for (const auto& [t, tolerance] : probes) {
    double total = 0.0;
    Vector3d moment = Vector3d::Zero();
    for (const Tet& k : kuhn) {
      for (const TetOverlap& o : {overlapVolume(t, k), overlapVolume(k, t)}) {
        ASSERT_TRUE(std::isfinite(o.volume) && o.centroid.allFinite() && o.area_normal_a.allFinite());
        ASSERT_GE(o.volume, 0.0);
        // Closed polyhedron even here (see AreaNormalsOfATimesMinusB).
        EXPECT_NEAR((o.area_normal_a + o.area_normal_b).norm(), 0.0, 1e-10 * o.surface_area + 1e-300);
      }
      const TetOverlap o = overlapVolume(t, k);
      total += o.volume;
      moment += o.volume * o.centroid;
    }
    const double v = naiveVolume(t);
    EXPECT_NEAR(total, v, tolerance);
    EXPECT_NEAR((moment - v * vertexMean(t)).norm(), 0.0, 2 * tolerance);  // moments: |c| <= sqrt(3)
  }
  // Distinct Kuhn tets touch along faces or the diagonal only: exactly no overlap.
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if (i == j) continue;
      EXPECT_EQ(overlapVolume(kuhn[i], kuhn[j]).volume, 0.0) << i << " " << j;
    }
}

}  // namespace
}  // namespace fracture::collide
