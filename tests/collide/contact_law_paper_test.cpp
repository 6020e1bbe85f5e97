// The paper's overlap penalty (O'Brien & Hodgins 1999 sec. 3.3) as the run applies it:
// contactResponse with `contact.law: paper` (collide/contact_law.hpp). The force
// f = max(0, k V - z a v_n) n acts at the overlap centroid on A and its negation on B,
// split over each tet's nodes by the centroid's barycentric weights, so the pair
// conserves linear and angular momentum. The patch here is built as the tet-tet contact
// builds it when the surfaces give no normal (collide/tet_contact.cpp, buildPatch):
// n = separatingDirection, a = |(area_normal_b - area_normal_a) / 2|.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>

#include "collide/contact_law.hpp"
#include "collide/overlap_volume.hpp"
#include "collide/random_tets.hpp"

namespace fracture::collide {
namespace {

using testing::Random;
using testing::translated;
using testing::unitRightTet;
using Eigen::Vector3d;
using Pair = testing::TetPair;
using Velocities = std::array<Vector3d, 4>;

const Velocities kRest{Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero()};

ContactPatch paperPatch(const Tet& a, const Tet& b, const Velocities& va = kRest, const Velocities& vb = kRest) {
  const TetOverlap o = overlapVolume(a, b);
  ContactPatch patch;
  patch.volume = o.volume;
  if (!(o.volume > 0)) return patch;
  patch.normal = separatingDirection(o, a, b);
  patch.area = (0.5 * (o.area_normal_b - o.area_normal_a)).norm();
  const Eigen::Vector4d wa = barycentricCoordinates(a, o.centroid);
  const Eigen::Vector4d wb = barycentricCoordinates(b, o.centroid);
  for (int j = 0; j < 4; ++j) {
    patch.weight[j] = wa[j];
    patch.weight[4 + j] = wb[j];
    patch.velocity[j] = va[j];
    patch.velocity[4 + j] = vb[j];
    patch.inverseMass[j] = patch.inverseMass[4 + j] = 1.0;
  }
  return patch;
}

ContactLawSettings paper(double stiffness, double impedance = 0) {
  ContactLawSettings s;
  s.law = ContactLaw::Paper;
  s.stiffness = stiffness;
  s.impedance = impedance;
  return s;
}

Vector3d forceOnA(const ContactResponse& r) { return r.force[0] + r.force[1] + r.force[2] + r.force[3]; }

// Node forces w_i f with |w_i| <= 1 for the centroid (inside both tets): sums of four
// O(|f|) terms and moments of terms O(|f| |p_i - o|), so 1e-12 relative leaves >1000 ulp
// over the barycentric solve's rounding. A's nodes carry f at the centroid (force and
// moment), B's its negation: the pair's net force and moment are zero.
TEST(PaperLaw, NodeForcesAreThePointForceAtTheCentroidAndConserveMomentum) {
  Random random(8);
  for (const Pair& p : testing::overlappingPairs(200, 61)) {
    const ContactPatch patch = paperPatch(p.a, p.b);
    const ContactResponse r = contactResponse(paper(1e9), patch, 1e-6);
    const Vector3d f = forceOnA(r);
    ASSERT_GT(f.norm(), 0.0);  // the pairs overlap by construction
    EXPECT_NEAR((f - 1e9 * patch.volume * patch.normal).norm(), 0.0, 1e-12 * f.norm());
    const TetOverlap o = overlapVolume(p.a, p.b);
    for (const Vector3d& origin : {Vector3d(0, 0, 0), random.point(10.0)}) {
      const double arm = (o.centroid - origin).norm() + 2.0;  // 2 > any |p_i - centroid|
      Vector3d moment_a = Vector3d::Zero(), moment_b = Vector3d::Zero(), net = Vector3d::Zero();
      for (int i = 0; i < 4; ++i) {
        moment_a += (p.a[i] - origin).cross(r.force[i]);
        moment_b += (p.b[i] - origin).cross(r.force[4 + i]);
        net += r.force[i] + r.force[4 + i];
      }
      const Vector3d applied = (o.centroid - origin).cross(f);
      EXPECT_NEAR(net.norm(), 0.0, 1e-12 * f.norm());
      EXPECT_NEAR((moment_a - applied).norm(), 0.0, 1e-12 * f.norm() * arm);
      EXPECT_NEAR((moment_b + applied).norm(), 0.0, 1e-12 * f.norm() * arm);
    }
  }
}

// The translated unit tet (OverlapVolume.TranslatedCopyMatchesAnalyticCorner): volume
// (1-t)^3/6 and A's normal +x, so the force on A is -k (1-t)^3/6 e_x at the centroid
// (t,0,0) + (1-t)(1,1,1)/4, and node i of A gets w_i of it. k V ~ 4e7 N from O(1)
// geometry: 1e-14 relative covers the rounding of V and of the direction. The energy
// is the paper law's k V^2 / (2 a).
TEST(PaperLaw, TranslatedCopyGetsTheAnalyticForce) {
  const double t = 0.5, k = 2e9, s = 1 - t;
  const Tet a = unitRightTet(), b = translated(a, Vector3d(t, 0, 0));
  const ContactPatch patch = paperPatch(a, b);
  const ContactResponse r = contactResponse(paper(k), patch, 1e-6);
  const Vector3d expected(-k * s * s * s / 6, 0, 0);
  EXPECT_NEAR((forceOnA(r) - expected).norm(), 0.0, 1e-14 * expected.norm());
  const Vector3d c = Vector3d(t, 0, 0) + s * Vector3d::Constant(0.25);
  const Eigen::Vector4d w(1 - c.sum(), c.x(), c.y(), c.z());  // barycentric in the unit tet
  for (int i = 0; i < 4; ++i) EXPECT_NEAR((r.force[i] - w[i] * expected).norm(), 0.0, 1e-14 * expected.norm());
  const double v = s * s * s / 6;
  EXPECT_NEAR(r.energy, k * v * v / (2 * patch.area), 1e-14 * k * v * v / patch.area);
}

// Damping: the translated copy with A moving at +2 m/s along x (into B), B at rest.
// n = -e_x, v_n = v_rel.n = -2, so |f| = k V + 2 z a; moving apart at 2 m/s gives
// k V - 2 z a, clamped at 0 (never pulling) when z a > k V / 2. Tangential sliding does
// not enter the normal force; only the relative velocity counts.
TEST(PaperLaw, DampingOpposesNormalApproachAndNeverPulls) {
  const double t = 0.25, s = 1 - t, v = s * s * s / 6, k = 1e6, z = 1e5;
  const Tet a = unitRightTet(), b = translated(a, Vector3d(t, 0, 0));
  const Vector3d u(2, 0, 0), slide(0, 3, 0);
  const Velocities approach{u + slide, u + slide, u + slide, u + slide};
  const Velocities separate{-u, -u, -u, -u};
  const double area = paperPatch(a, b).area;
  ASSERT_GT(area, 0.0);
  // Products of O(1) exact-ish numbers with 1e6: 1e-14 relative covers their rounding.
  const double tol = 1e-14 * (k + 2 * z * area / v);
  EXPECT_NEAR(forceOnA(contactResponse(paper(k, z), paperPatch(a, b, approach), 1e-6)).x(), -(k * v + 2 * z * area),
              tol);
  EXPECT_NEAR(forceOnA(contactResponse(paper(k, z), paperPatch(a, b, separate), 1e-6)).x(), -(k * v - 2 * z * area),
              tol);
  const double pulling = k * v / area;  // z a = k V: exactly balanced at 1 m/s, clamped at 2
  EXPECT_EQ(forceOnA(contactResponse(paper(k, pulling), paperPatch(a, b, separate), 1e-6)).norm(), 0.0);
  const Velocities towards{-u, -u, -u, -u};
  EXPECT_NEAR(forceOnA(contactResponse(paper(k, z), paperPatch(a, b, kRest, towards), 1e-6)).x(),
              -(k * v + 2 * z * area), tol);
}

// A rigid motion of both tets together (v(x) = u + omega x x, linear, so interpolated
// exactly at the centroid) has no relative velocity: the damped force equals the
// undamped one. 1e-12 relative to k V covers the barycentric rounding of |v| ~ 30 m/s.
TEST(PaperLaw, CommonRigidMotionIsNotDamped) {
  Random random(4);
  for (const Pair& p : testing::overlappingPairs(100, 63)) {
    const Vector3d u = random.point(3.0), omega = random.point(3.0);
    Velocities va, vb;
    for (int i = 0; i < 4; ++i) {
      va[i] = u + omega.cross(p.a[i]);
      vb[i] = u + omega.cross(p.b[i]);
    }
    const ContactPatch moving = paperPatch(p.a, p.b, va, vb);
    const Vector3d damped = forceOnA(contactResponse(paper(1e9, 1e4), moving, 1e-6));
    const Vector3d elastic = forceOnA(contactResponse(paper(1e9), moving, 1e-6));
    EXPECT_NEAR((damped - elastic).norm(), 0.0, 1e-12 * 1e9 * moving.volume + 1e-9 * 1e4 * moving.area);
  }
}

// No overlap, no force: disjoint pairs give exactly zero node forces (never NaN).
TEST(PaperLaw, ZeroForDisjointTets) {
  const Tet a = unitRightTet(), b = translated(a, Vector3d(2, 0, 0));
  const ContactResponse r = contactResponse(paper(1e9, 1e5), paperPatch(a, b), 1e-6);
  for (const Vector3d& f : r.force) EXPECT_EQ(f.norm(), 0.0);
  EXPECT_EQ(r.energy, 0.0);
}

}  // namespace
}  // namespace fracture::collide
