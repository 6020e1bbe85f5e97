#include "sim/separation_bound.hpp"

#include <algorithm>
#include <cmath>

#include "sim/block_stress.hpp"
#include "sim/wide_vector_clones.hpp"

namespace fracture::sim {

namespace {

constexpr double kInverseSqrt3 = 0.5773503;  // 1/sqrt(3) = 0.57735027, rounded up

// Upper bound on the largest and lower bound on the smallest eigenvalue of the symmetric
// matrix [[a00 a01 a02] [. a11 a12] [. . a22]]: the tighter of the deviatoric bound and
// Gershgorin's discs. Branch-free so the lane loop vectorizes.
[[gnu::always_inline]] inline void eigenvalueRange(double a00, double a11, double a22, double a01, double a02,
                                                   double a12, double& hi, double& lo) {
  const double p = (a00 + a11 + a22) * (1.0 / 3.0);
  const double d0 = a00 - p, d1 = a11 - p, d2 = a22 - p;
  const double dev2 = d0 * d0 + d1 * d1 + d2 * d2 + 2 * (a01 * a01 + a02 * a02 + a12 * a12);
  const double r = std::sqrt((2.0 / 3.0) * dev2);
  const double q01 = std::abs(a01), q02 = std::abs(a02), q12 = std::abs(a12);
  const double g0 = q01 + q02, g1 = q01 + q12, g2 = q02 + q12;
  const double gHi = std::max(std::max(a00 + g0, a11 + g1), a22 + g2);
  const double gLo = std::min(std::min(a00 - g0, a11 - g1), a22 - g2);
  hi = std::min(p + r, gHi);
  lo = std::max(p - r, gLo);
}

// Whether the force pass's corner forces are the decomposition's f_i under this law:
// St. Venant-Kirchhoff's P = F S is formed by the same operations (blockBound then writes
// one array for both; boundForceIsPassForce asks the same of every material).
constexpr bool passForceIsBoundForce(ElasticModel model) { return model == ElasticModel::StVenantKirchhoff; }

template <bool Viscous, ElasticModel Model>
[[gnu::always_inline]] inline void blockBound(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v,
                                              const Material& m, CornerScreen* corner, Vec3* boundForce,
                                              Vec3* passForce, double* passJacobian, int onlyMaterial = -1) {
  constexpr int L = kBlock;
  const double* g = &eb.grad[b * 12 * L];  // g[(c * 3 + axis) * L + lane]
  const double* vol = &eb.volume[b * L];
  BlockCorners p;
  gatherBlockCorners<Viscous>(eb, b, x, v, p);

  const StressModuli k(m);
  // |d sigma|_2 <= 2 (3 lambda + 2 mu) max|d E_ij|, likewise for the viscous part.
  const double stiffness = 2 * (3 * std::abs(m.lambda) + 2 * std::abs(m.mu));
  const double viscosity = 2 * (3 * std::abs(m.phi) + 2 * std::abs(m.psi));
  // force: the decomposition's f_i = -vol F S beta_i; pass: the force kernel's output
  // (the same array for St. Venant-Kirchhoff, where P = F S by the same operations).
  constexpr bool kSeparatePass = !passForceIsBoundForce(Model);
  alignas(64) double out[4][L], plus[4][L], force[4][3][L], det[L], separate[4][3][L];
  double(&pass)[4][3][L] = kSeparatePass ? separate : force;
  for (int l = 0; l < L; ++l) {
    const LaneStress st = laneStress<Viscous, Model>(g, p, l, k);
    laneForcePass<Viscous, Model>(g, l, vol[l], st, k, pass, det[l]);
    const double e00 = st.e00, e11 = st.e11, e22 = st.e22, e01 = st.e01, e02 = st.e02, e12 = st.e12;
    const double s00 = st.s00, s11 = st.s11, s22 = st.s22, s01 = st.s01, s02 = st.s02, s12 = st.s12;
    [[maybe_unused]] const double rate2 = st.rate2;  // |Fdot|_F^2
    // The paper's stress is sigma = 2 S (doubled strain, internal_force.hpp).
    double sHi, sLo, eHi, eLo;
    eigenvalueRange(2 * s00, 2 * s11, 2 * s22, 2 * s01, 2 * s02, 2 * s12, sHi, sLo);
    eigenvalueRange(e00, e11, e22, e01, e02, e12, eHi, eLo);
    const double normF2 = std::max(0.0, 1 + 2 * eHi);  // |F|_2^2
    // The decomposition (separation_tensor.cpp) computes sigma in another order of
    // operations. E = (F^T F - I) / 2 cancels, so its rounding error is absolute, a few
    // ulp of |F|^2, not relative: widen the stress range by a bound on what such errors
    // can change (1e-12 is some 10^3 ulp), so the screen stays conservative for any strain.
    double slack = stiffness * (1 + normF2);
    if constexpr (Viscous) slack += viscosity * std::sqrt(normF2 * rate2);
    // The stable Neo-Hookean S sums mu I and a cofactor term that may be far larger than
    // either strain: its rounding is relative to that term (block_stress.hpp).
    if constexpr (Model == ElasticModel::StableNeoHookean) slack += 2 * st.termScale;
    sHi += 1e-12 * slack;
    sLo -= 1e-12 * slack;
    const double normF = std::sqrt(normF2);  // |F|_2
    const double tPlus = std::max(0.0, sHi), tMinus = std::max(0.0, -sLo);
    const double w = 0.25 * vol[l] * normF;
    const double p00 = 2 * s00, p11 = 2 * s11, p22 = 2 * s22, p01 = 2 * s01, p02 = 2 * s02, p12 = 2 * s12;
    // F S (S + Sv as handed to the decomposition), for the corner forces f_i = -vol F S beta_i.
    const double a00 = st.f00 * s00 + st.f01 * s01 + st.f02 * s02, a01 = st.f00 * s01 + st.f01 * s11 + st.f02 * s12,
                 a02 = st.f00 * s02 + st.f01 * s12 + st.f02 * s22;
    const double a10 = st.f10 * s00 + st.f11 * s01 + st.f12 * s02, a11 = st.f10 * s01 + st.f11 * s11 + st.f12 * s12,
                 a12 = st.f10 * s02 + st.f11 * s12 + st.f12 * s22;
    const double a20 = st.f20 * s00 + st.f21 * s01 + st.f22 * s02, a21 = st.f20 * s01 + st.f21 * s11 + st.f22 * s12,
                 a22 = st.f20 * s02 + st.f21 * s12 + st.f22 * s22;
    // What the decomposition's forces may differ from these bounds and these forces by
    // (kSplitError of the stress's range per corner, separation_bound.hpp).
    const double splitSlack = kSplitError * 2 * w * (tPlus + tMinus);
    // t+^2 / (t+ + t-) and t-^2 / (t+ + t-), widened by 1e-12 for the division's rounding
    // (both are 0 when the stress range is empty: then plus2 = minus2 = 0 anyway).
    const double range = tPlus + tMinus, inverse = range > 0 ? (1 + 1e-12) / range : 0.0;
    const double plusShare = tPlus * tPlus * inverse, minusShare = tMinus * tMinus * inverse;
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      const double nb2 = g0 * g0 + g1 * g1 + g2 * g2;
      // q = beta^T sigma beta. With P = |b|^2 on the positive eigenspace, b^T sigma+ b <= t+ P
      // and b^T sigma- b >= -t- (|b|^2 - P), so q + t- |b|^2 >= b^T sigma+ b (1 + t- / t+):
      // |sigma+ b|^2 <= t+ b^T sigma+ b <= t+^2 (q + t- |b|^2) / (t+ + t-), and likewise
      // |sigma- b|^2 <= t-^2 (t+ |b|^2 - q) / (t+ + t-).
      const double q = g0 * (p00 * g0 + p01 * g1 + p02 * g2) + g1 * (p01 * g0 + p11 * g1 + p12 * g2) +
                       g2 * (p02 * g0 + p12 * g1 + p22 * g2);
      const double qSlack = 1e-12 * (tPlus + tMinus) * nb2;  // rounding of q, far above it
      const double plus2 = std::min(tPlus * tPlus * nb2, plusShare * std::max(0.0, q + tMinus * nb2 + qSlack));
      const double minus2 = std::min(tMinus * tMinus * nb2, minusShare * std::max(0.0, tPlus * nb2 - q + qSlack));
      const double tensileNorm = std::sqrt(plus2);
      out[c][l] = w * (tensileNorm + std::sqrt(minus2));
      // |beta_i|_1 >= |beta_i|: no square root for the slack.
      plus[c][l] = 2 * w * tensileNorm + 3 * splitSlack * (std::abs(g0) + std::abs(g1) + std::abs(g2));
      if constexpr (kSeparatePass) {
        force[c][0][l] = -vol[l] * (a00 * g0 + a01 * g1 + a02 * g2);
        force[c][1][l] = -vol[l] * (a10 * g0 + a11 * g1 + a12 * g2);
        force[c][2][l] = -vol[l] * (a20 * g0 + a21 * g1 + a22 * g2);
      }
    }
  }

  const std::size_t first = b * L;
  const int real = realLanes(eb, b);
  const uint8_t* laneMaterial = &eb.material[b * L];
  // The bound's force goes where the pass's does when they are one array (and then the
  // same numbers: kSeparatePass is false).
  const bool ownForce = kSeparatePass || boundForce != passForce;
  for (int l = 0; l < real; ++l) {
    if (onlyMaterial >= 0 && laneMaterial[l] != onlyMaterial) continue;
    for (int c = 0; c < 4; ++c) {
      CornerScreen& o = corner[(first + l) * 4 + c];
      o.bound = out[c][l];
      o.tensile = plus[c][l];
      if (ownForce) boundForce[(first + l) * 4 + c] = Vec3(force[c][0][l], force[c][1][l], force[c][2][l]);
    }
    if (passForce) {
      for (int c = 0; c < 4; ++c) passForce[(first + l) * 4 + c] = Vec3(pass[c][0][l], pass[c][1][l], pass[c][2][l]);
      passJacobian[first + l] = det[l];
    }
  }
}

// One clone choice per range of blocks, not per block (plain functions: GCC's
// target_clones does not take templates).
#define FRACTURE_RANGE_BOUND(name, viscous, model)                                                           \
  FRACTURE_WIDE_CLONES void name(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x, \
                                 const Vec3* v, const Material& m, CornerScreen* cornerBound, Vec3* boundForce,   \
                                 Vec3* passForce, double* passJacobian) {                                        \
    for (std::size_t b = begin; b < end; ++b)                                                                    \
      blockBound<viscous, model>(eb, b, x, v, m, cornerBound, boundForce, passForce, passJacobian);              \
  }
FRACTURE_RANGE_BOUND(viscousBound, true, ElasticModel::StVenantKirchhoff)
FRACTURE_RANGE_BOUND(elasticBound, false, ElasticModel::StVenantKirchhoff)
FRACTURE_RANGE_BOUND(viscousNeoHookeanBound, true, ElasticModel::StableNeoHookean)
FRACTURE_RANGE_BOUND(elasticNeoHookeanBound, false, ElasticModel::StableNeoHookean)
#undef FRACTURE_RANGE_BOUND

// Several materials: each block once per distinct material of its lanes, keeping that
// material's lanes (as the force kernel, blocked_force_kernel.cpp).
template <bool Viscous>
[[gnu::always_inline]] inline void mixedBound(const ElementBlocks& eb, std::size_t begin, std::size_t end,
                                              const Vec3* x, const Vec3* v, const Materials& m, CornerScreen* cornerBound,
                                              Vec3* boundForce, Vec3* passForce, double* passJacobian) {
  for (std::size_t b = begin; b < end; ++b)
    forEachLaneMaterial(eb, b, [&](std::size_t material, int only) {
      const Material& mat = m[material];
      if (mat.model == ElasticModel::StableNeoHookean)
        blockBound<Viscous, ElasticModel::StableNeoHookean>(eb, b, x, v, mat, cornerBound, boundForce, passForce,
                                                            passJacobian, only);
      else
        blockBound<Viscous, ElasticModel::StVenantKirchhoff>(eb, b, x, v, mat, cornerBound, boundForce, passForce,
                                                             passJacobian, only);
    });
}
FRACTURE_WIDE_CLONES void viscousMixedBound(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                            const Vec3* v, const Materials& m, CornerScreen* cornerBound,
                                            Vec3* boundForce, Vec3* passForce, double* passJacobian) {
  mixedBound<true>(eb, begin, end, x, v, m, cornerBound, boundForce, passForce, passJacobian);
}
FRACTURE_WIDE_CLONES void elasticMixedBound(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                            const Vec3* v, const Materials& m, CornerScreen* cornerBound,
                                            Vec3* boundForce, Vec3* passForce, double* passJacobian) {
  mixedBound<false>(eb, begin, end, x, v, m, cornerBound, boundForce, passForce, passJacobian);
}

}  // namespace

void blockedSeparationBound(bool viscous, const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                            const Vec3* v, const Materials& mats, CornerScreen* cornerBound, Vec3* boundForce,
                            Vec3* passForce, double* passJacobian) {
  if (!mats.single()) {
    (viscous ? viscousMixedBound : elasticMixedBound)(eb, begin, end, x, v, mats, cornerBound, boundForce, passForce,
                                                      passJacobian);
    return;
  }
  const Material& m = mats[0];
  const bool nh = m.model == ElasticModel::StableNeoHookean;
  if (viscous)
    (nh ? viscousNeoHookeanBound : viscousBound)(eb, begin, end, x, v, m, cornerBound, boundForce, passForce,
                                                 passJacobian);
  else
    (nh ? elasticNeoHookeanBound : elasticBound)(eb, begin, end, x, v, m, cornerBound, boundForce, passForce,
                                                 passJacobian);
}

bool boundForceIsPassForce(const Materials& m) {
  for (std::size_t i = 0; i < m.size(); ++i)
    if (!passForceIsBoundForce(m[i].model)) return false;
  return true;
}

double nodeSeparationBound(const TetMesh& mesh, const CornerScreen* corner, const Vec3* boundForce, std::size_t n) {
  double bound = 0, tensile = 0, f0 = 0, f1 = 0, f2 = 0;
  for (int32_t k = mesh.incidenceStart[n]; k < mesh.incidenceStart[n + 1]; ++k) {
    const CornerScreen& c = corner[mesh.incidence[k]];
    const Vec3& f = boundForce[mesh.incidence[k]];
    bound += c.bound;
    tensile += c.tensile;
    f0 += f[0], f1 += f[1], f2 += f[2];
  }
  const double total = std::sqrt(f0 * f0 + f1 * f1 + f2 * f2);  // |F|
  return std::min({bound, tensile + 0.5 * total, 0.5 * tensile + kInverseSqrt3 * total});
}

}  // namespace fracture::sim
