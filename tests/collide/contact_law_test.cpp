// The contact law's potential (collide/contact_law.hpp): the analytic gradient of the
// overlap volume V and of the energy E = k V^2 / 2 against central finite differences,
// on random and nearly degenerate tet pairs and on tets crossing a plane; the momentum
// the gradient conserves; and the damping's power.
//
// FD stencil, step and tolerance. V is piecewise cubic in each coordinate: between
// changes of the intersection's combinatorics (a vertex crossing a plane, an edge an
// edge) the five-point stencil (f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h, exact for
// quartics, has no truncation error at all, so h can be large enough that rounding does
// not matter. What limits h from above is the smallest feature of the configuration
// (the stencil should rarely straddle a change of combinatorics: an overlap's size, a
// sliver's thickness, a small offset between nearly coplanar faces); from below, V's own
// accuracy: the clip snaps a vertex within 1e-12 L of a plane onto it
// (tet_intersection.hpp), which moves V by about 1e-12 L area(P), a relative FD error
// near 1e-12 L / h where a snap happens. So h = min(1e-6, 1e-2 x feature) L, 1e-7 L for
// the nearly coplanar faces. Measured worst errors over the sets, for the record: with
// 1e-4 L the random pairs reached 9e-7 (stencils straddling changes of combinatorics),
// with 1e-7 L the slivers 3.4e-6 (snapping); 1e-6 L gave at most 4.8e-7 (shared faces,
// slivers), a margin of 2 under the 1e-6 the issue asks for. Overlaps below 1e-7 L^3
// (smaller than about L / 200) are left out of the FD sets: there no h is both well
// below the overlap's size and well above 1e-6 L (with them in, the worst error rose to
// 6e-6). Errors are relative to the pair's largest |dV/dx_i|.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "collide/contact_law.hpp"
#include "collide/halfspace_overlap.hpp"
#include "collide/overlap_volume.hpp"
#include "random_tets.hpp"

namespace fracture::collide {
namespace {

using testing::Random;
using testing::TetPair;
using Vec3 = Eigen::Vector3d;

constexpr double kTolerance = 1e-6;  // relative, asked for by the issue
constexpr double kSmallestOverlap = 1e-7;  // x L^3, see above

double stepFor(double feature) { return std::min(1e-6, 1e-2 * feature); }  // x L, see above

double volumeOf(const Tet& a, const Tet& b) { return overlapVolume(a, b).volume; }

OverlapGradient analytic(const Tet& a, const Tet& b) { return overlapGradient(intersectTets(a, b), a, b); }

double scaleOf(const OverlapGradient& g, int count) {
  double s = 0;
  for (int i = 0; i < count; ++i) s = std::max(s, g.gradient[i].norm());
  return s;
}

// Finite differences of f over the 8 nodes (a's then b's), step h: the five-point
// central stencil, or (sided = +1 / -1) the forward / backward difference.
std::array<Vec3, 8> finiteDifference(const std::function<double(const Tet&, const Tet&)>& f, const Tet& a,
                                     const Tet& b, double h, int sided = 0) {
  std::array<Vec3, 8> out;
  for (int i = 0; i < 8; ++i)
    for (int d = 0; d < 3; ++d) {
      const auto at = [&](double shift) {
        Tet x = a, y = b;
        (i < 4 ? x[i] : y[i - 4])[d] += shift;
        return f(x, y);
      };
      out[i][d] = sided > 0   ? (at(h) - at(0)) / h
                  : sided < 0 ? (at(0) - at(-h)) / h
                              : (at(-2 * h) - 8 * at(-h) + 8 * at(h) - at(2 * h)) / (12 * h);
    }
  return out;
}

double lengthOf(const Tet& a, const Tet& b) { return std::max(boxExtent(a), boxExtent(b)); }

// Largest relative error of the analytic dV (and of dE = k V dV, k = 1) over the pair.
struct Errors {
  double volume = 0, energy = 0;
};
Errors compare(const Tet& a, const Tet& b, double feature = 1) {
  const double h = stepFor(feature) * lengthOf(a, b);
  const OverlapGradient g = analytic(a, b);
  const double v = volumeOf(a, b);
  const auto fdV = finiteDifference(volumeOf, a, b, h);
  const auto fdE = finiteDifference([](const Tet& x, const Tet& y) { return 0.5 * std::pow(volumeOf(x, y), 2); }, a,
                                    b, h);
  const double scale = scaleOf(g, 8);
  Errors e;
  for (int i = 0; i < 8; ++i) {
    e.volume = std::max(e.volume, (fdV[i] - g.gradient[i]).norm() / scale);
    e.energy = std::max(e.energy, (fdE[i] - v * g.gradient[i]).norm() / (v * scale));
  }
  return e;
}

void expectMomentum(const Tet& a, const Tet& b, const OverlapGradient& g) {
  // V is unchanged by a rigid motion of both tets: sum dV/dx_i = 0 and sum x_i x dV/dx_i
  // = 0. Rounding: the polygons close to about 1e-15 of their area.
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  const Vec3 o = a[0];
  for (int i = 0; i < 8; ++i) {
    force += g.gradient[i];
    moment += ((i < 4 ? a[i] : b[i - 4]) - o).cross(g.gradient[i]);
  }
  // The area vectors close to the rounding of the polygons' vertices, a few ulp of L, so
  // the bound is relative to L^2 (L^3 for the moment): measured below 2e-13 L^2.
  const double length = lengthOf(a, b);
  EXPECT_LT(force.norm(), 1e-12 * length * length);
  EXPECT_LT(moment.norm(), 1e-12 * length * length * length);
}

TEST(ContactLaw, VolumeAndEnergyGradientsMatchFiniteDifferencesOnRandomPairs) {
  auto pairs = testing::overlappingPairs(1200, 1401);
  std::erase_if(pairs, [](const TetPair& p) {
    return volumeOf(p.a, p.b) < kSmallestOverlap * std::pow(lengthOf(p.a, p.b), 3);
  });
  ASSERT_GE(pairs.size(), 1000u);
  Errors worst;
  for (const TetPair& p : pairs) {
    const Errors e = compare(p.a, p.b);
    worst.volume = std::max(worst.volume, e.volume);
    worst.energy = std::max(worst.energy, e.energy);
    expectMomentum(p.a, p.b, analytic(p.a, p.b));
  }
  RecordProperty("worst_dV", std::to_string(worst.volume));
  std::printf("random pairs: worst relative error dV %.2e, dE %.2e\n", worst.volume, worst.energy);
  EXPECT_LT(worst.volume, kTolerance);
  EXPECT_LT(worst.energy, kTolerance);
}

// Nearly degenerate pairs, 1000 in all: 250 of each family, with the family's smallest
// feature (x L) for the FD step.
constexpr std::array<double, 4> kFeature = {1e-3, 1e-5, 1.0, 1e-3};
std::vector<TetPair> nearlyDegeneratePairs(std::uint64_t seed) {
  Random r(seed);
  std::vector<TetPair> out;
  while (out.size() < 1000) {
    const int family = static_cast<int>(out.size() / 250);
    const Tet a = testing::randomTet(r, Vec3::Zero(), 1.0);
    const TetPlanes planes = tetPlanes(a);
    const int f = static_cast<int>(r.uniform() * 4) % 4;
    const Vec3 n = planes.normal[f];
    Tet b;
    if (family == 0) {
      // Shared face: b is a's face f with a new apex outside, pushed 1e-3 L into a.
      for (int i = 0; i < 4; ++i) b[i] = a[i];
      b[f] = a[f] + 2 * n.dot(a[(f + 1) % 4] - a[f]) * n + 0.3 * r.point(0.5);
      b = testing::translated(b, -1e-3 * n);
    } else if (family == 1) {
      // Nearly coplanar faces: b inside a's face-f slab, its face on a's plane tilted by
      // 1e-4 rad and lifted 1e-5 L out, poking out through a's face.
      const Vec3 c = vertexMean(a);
      for (int i = 0; i < 4; ++i) b[i] = c + 0.6 * (a[i] - c);
      const Vec3 lift = (planes.offset[f] - n.dot(b[(f + 1) % 4])) * n + 1e-5 * n;
      b = testing::translated(b, lift);
      const Eigen::Matrix3d tilt = Eigen::AngleAxisd(1e-4, r.point(1).cross(n).normalized()).toRotationMatrix();
      b = testing::transformed(testing::translated(b, -c), tilt, c);
      b = testing::translated(b, 0.2 * (r.point(1) - n.dot(r.point(1)) * n));
    } else if (family == 2) {
      // Containment: b well inside a, or a small tet of b's size poking one vertex out.
      const Vec3 c = vertexMean(a);
      const double s = r.uniform(0.05, 0.4);
      for (int i = 0; i < 4; ++i) b[i] = c + s * (r.rotation() * (a[i] - c));
      if (out.size() % 2) b[0] += 0.5 * (a[f] - c);
    } else {
      // Slivers: b nearly flat (height 1e-3 of its size) through a.
      for (auto& x : b) x = r.point(0.8);
      const Vec3 m = (b[0] + b[1] + b[2]) / 3, u = (b[1] - b[0]).cross(b[2] - b[0]).normalized();
      b[3] = m + 1e-3 * u + 0.01 * r.point(1);
    }
    if (volumeOf(a, b) > kSmallestOverlap * std::pow(lengthOf(a, b), 3)) out.push_back({a, b});
  }
  return out;
}

TEST(ContactLaw, GradientsMatchFiniteDifferencesOnNearlyDegeneratePairs) {
  const auto pairs = nearlyDegeneratePairs(1402);
  std::array<double, 4> worst{};
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Errors e = compare(pairs[k].a, pairs[k].b, kFeature[k / 250]);
    worst[k / 250] = std::max(worst[k / 250], std::max(e.volume, e.energy));
    expectMomentum(pairs[k].a, pairs[k].b, analytic(pairs[k].a, pairs[k].b));
  }
  std::printf("worst relative error: shared face %.2e, nearly coplanar %.2e, containment %.2e, sliver %.2e\n",
              worst[0], worst[1], worst[2], worst[3]);
  for (double w : worst) EXPECT_LT(w, kTolerance);
}

TEST(ContactLaw, OneWalkVolumeAndGradientAreTheTwoCallsBits) {
  // overlapVolumeGradient does overlapMoments's and overlapGradient's arithmetic in one
  // loop, the same operations in the same order (the build contracts no multiply-add), so
  // the tolerance is zero: every bit of V, the centroid and dV/dx. Random overlapping
  // pairs, the nearly degenerate families (shared faces, near-coplanar faces, containment,
  // slivers) and pairs apart or barely touching (volume 0, no gradient). At or below the
  // threshold the gradient is not formed.
  std::vector<TetPair> pairs = testing::overlappingPairs(500, 1407);
  const auto hard = nearlyDegeneratePairs(1408);
  pairs.insert(pairs.end(), hard.begin(), hard.end());
  Random r(1409);
  for (int k = 0; k < 300; ++k)
    pairs.push_back({testing::randomTet(r, Vec3::Zero(), 1.0), testing::randomTet(r, r.point(2.0), 1.0)});
  int overlapping = 0;
  for (const TetPair& p : pairs) {
    const TetIntersection inter = intersectTets(p.a, p.b);
    const TetOverlap moments = overlapMoments(inter, p.a, p.b);
    const OverlapGradient gradient = overlapGradient(inter, p.a, p.b);
    const OverlapVolumeGradient both = overlapVolumeGradient(inter, p.a, p.b, 0.0);
    EXPECT_EQ(both.volume, moments.volume);
    for (int d = 0; d < 3; ++d) EXPECT_EQ(both.centroid[d], moments.centroid[d]);
    for (int i = 0; i < 8; ++i)
      for (int d = 0; d < 3; ++d) EXPECT_EQ(both.gradient.gradient[i][d], gradient.gradient[i][d]);
    overlapping += moments.volume > 0;
    const OverlapVolumeGradient within = overlapVolumeGradient(inter, p.a, p.b, moments.volume);
    EXPECT_EQ(within.volume, moments.volume);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(within.gradient.gradient[i].squaredNorm(), 0.0);
  }
  EXPECT_GE(overlapping, 1500);  // the 500 random and 1000 degenerate pairs overlap by construction
  EXPECT_LT(overlapping, static_cast<int>(pairs.size()));  // and some of the far ones do not
}

TEST(ContactLaw, ExactlyCoplanarFacesGiveAOneSidedDerivative) {
  // b is a shrunk about a point of a's face 0, so b's face 0 lies in a's face-0 plane with
  // the same outward normal: V is not differentiable across that plane. What is asserted:
  // each component of the analytic gradient lies between the forward and the backward
  // difference (it is one of the one-sided derivatives, not something else).
  Random r(1403);
  for (int trial = 0; trial < 100; ++trial) {
    const Tet a = testing::randomTet(r, Vec3::Zero(), 1.0);
    const Vec3 p = (a[1] + a[2] + a[3]) / 3;
    Tet b;
    for (int i = 0; i < 4; ++i) b[i] = p + 0.5 * (a[i] - p) + (i ? Vec3(0.1 * (a[i] - p)) : Vec3::Zero());
    if (!(volumeOf(a, b) > 1e-6)) continue;
    const double h = 1e-7 * lengthOf(a, b);  // one-sided: truncation ~h, rounding 1e-12 L / h
    const auto fwd = finiteDifference(volumeOf, a, b, h, +1), bwd = finiteDifference(volumeOf, a, b, h, -1);
    const OverlapGradient g = analytic(a, b);
    const double tol = kTolerance * scaleOf(g, 8);
    for (int i = 0; i < 8; ++i)
      for (int d = 0; d < 3; ++d) {
        EXPECT_GE(g.gradient[i][d], std::min(fwd[i][d], bwd[i][d]) - tol) << trial << " " << i << " " << d;
        EXPECT_LE(g.gradient[i][d], std::max(fwd[i][d], bwd[i][d]) + tol) << trial << " " << i << " " << d;
      }
  }
}

TEST(ContactLaw, HalfSpaceGradientMatchesFiniteDifferences) {
  Random r(1404);
  double worst = 0;
  int cases = 0;
  while (cases < 1000) {
    const Tet t = testing::randomTet(r, Vec3::Zero(), 1.0);
    const Vec3 n = r.rotation().col(0);
    const double offset = r.uniform(-0.8, 0.8);
    const auto volume = [&](const Tet& x, const Tet&) { return halfSpaceOverlap(x, n, offset).volume; };
    if (!(volume(t, t) > kSmallestOverlap * std::pow(boxExtent(t), 3))) continue;
    ++cases;
    const OverlapGradient g = halfSpaceGradient(t, n, offset);
    const auto fd = finiteDifference(volume, t, t, stepFor(1.0) * boxExtent(t));
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < 4; ++i) {
      worst = std::max(worst, (fd[i] - g.gradient[i]).norm() / scaleOf(g, 4));
      sum += g.gradient[i];
    }
    // Translation along the plane leaves V unchanged, and moving it out by dz removes the
    // section: sum_i dV/dx_i = -section n.
    EXPECT_NEAR((sum + halfSpaceOverlap(t, n, offset).cross_section * n).norm(), 0.0, 1e-12 * scaleOf(g, 4));
  }
  std::printf("half-space: worst relative error dV %.2e\n", worst);
  EXPECT_LT(worst, kTolerance);
}

TEST(ContactLaw, HydrostaticPotentialGradientMatchesFiniteDifferences) {
  // psi = integral of the depth over T n H (contact_law.hpp): its gradient against the
  // five-point stencil (psi is a piecewise quartic of each coordinate, so the stencil,
  // exact for quartics, again has no truncation error between vertex crossings), and
  // sum_i dpsi/dx_i = -V n (the pressure's resultant, Archimedes).
  Random r(1407);
  double worst = 0;
  int cases = 0;
  while (cases < 1000) {
    const Tet t = testing::randomTet(r, Vec3::Zero(), 1.0);
    const Vec3 n = r.rotation().col(0);
    const double offset = r.uniform(-0.8, 0.8);
    const auto psi = [&](const Tet& x, const Tet&) { return halfSpacePotential(x, n, offset).psi; };
    const double volume = halfSpaceOverlap(t, n, offset).volume;
    if (!(volume > kSmallestOverlap * std::pow(boxExtent(t), 3))) continue;
    ++cases;
    const HalfSpacePotential p = halfSpacePotential(t, n, offset);
    const auto fd = finiteDifference(psi, t, t, stepFor(1.0) * boxExtent(t));
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < 4; ++i) {
      worst = std::max(worst, (fd[i] - p.gradient.gradient[i]).norm() / scaleOf(p.gradient, 4));
      sum += p.gradient.gradient[i];
    }
    EXPECT_NEAR((sum + volume * n).norm(), 0.0, 1e-12 * std::pow(boxExtent(t), 3));
  }
  std::printf("hydrostatic half-space: worst relative error dpsi %.2e\n", worst);
  EXPECT_LT(worst, kTolerance);
}

TEST(ContactLaw, PotentialDampingNeverAddsEnergyAndConservesMomentum) {
  // The damped force's power on random overlaps and velocities is at most the elastic
  // force's (the damping part never does positive work), and the eight node forces sum
  // to zero with zero moment.
  Random r(1405);
  const auto pairs = testing::overlappingPairs(200, 1406);
  ContactLawSettings s;
  s.stiffness = 1e9;
  s.impedance = 1e6;
  for (const TetPair& p : pairs) {
    ContactPatch patch;
    const TetIntersection inter = intersectTets(p.a, p.b);
    patch.volume = overlapMoments(inter, p.a, p.b).volume;
    patch.dV = overlapGradient(inter, p.a, p.b);
    for (int i = 0; i < 8; ++i) {
      patch.velocity[i] = r.point(1.0);
      patch.inverseMass[i] = r.uniform(0.5, 2.0);
    }
    const ContactResponse damped = contactResponse(s, patch, 1e-6);
    ContactLawSettings elastic = s;
    elastic.impedance = 0;
    const ContactResponse spring = contactResponse(elastic, patch, 1e-6);
    double damping_power = 0, scale = 0;
    Vec3 net = Vec3::Zero(), moment = Vec3::Zero();
    for (int i = 0; i < 8; ++i) {
      damping_power += (damped.force[i] - spring.force[i]).dot(patch.velocity[i]);
      scale += damped.force[i].norm() * patch.velocity[i].norm();
      net += damped.force[i];
      moment += (i < 4 ? p.a[i] : p.b[i - 4]).cross(damped.force[i]);
    }
    EXPECT_LE(damping_power, 1e-12 * scale);
    EXPECT_LT(net.norm(), 1e-12 * (scaleOf(patch.dV, 8) * s.stiffness * patch.volume + 1));
    EXPECT_LT(moment.norm(), 1e-11 * (scaleOf(patch.dV, 8) * s.stiffness * patch.volume + 1));
  }
}

}  // namespace
}  // namespace fracture::collide
