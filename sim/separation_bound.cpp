#include "sim/separation_bound.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::sim {

namespace {

// Upper bound on the largest and lower bound on the smallest eigenvalue of the symmetric
// matrix [[a00 a01 a02] [. a11 a12] [. . a22]]: the tighter of the deviatoric bound and
// Gershgorin's discs. Branch-free so the lane loop vectorizes.
inline void eigenvalueRange(double a00, double a11, double a22, double a01, double a02, double a12, double& hi,
                            double& lo) {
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

}  // namespace

template <bool Viscous>
void blockedSeparationBound(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v, const Material& m,
                            double* cornerBound) {
  constexpr int L = kBlock;
  const int32_t* node = &eb.node[b * 4 * L];
  const double* g = &eb.grad[b * 12 * L];  // g[(c * 3 + axis) * L + lane]
  const double* vol = &eb.volume[b * L];

  alignas(64) double px[4][3][L], pv[4][3][L];
  for (int c = 0; c < 4; ++c)
    for (int l = 0; l < L; ++l) {
      const Vec3& p = x[node[c * L + l]];
      px[c][0][l] = p[0];
      px[c][1][l] = p[1];
      px[c][2][l] = p[2];
      if constexpr (Viscous) {
        const Vec3& q = v[node[c * L + l]];
        pv[c][0][l] = q[0];
        pv[c][1][l] = q[1];
        pv[c][2][l] = q[2];
      }
    }

  const double lam = m.lambda, twoMu = 2 * m.mu, phi = m.phi, twoPsi = 2 * m.psi;
  // |d sigma|_2 <= 2 (3 lambda + 2 mu) max|d E_ij|, likewise for the viscous part.
  const double stiffness = 2 * (3 * std::abs(lam) + 2 * std::abs(m.mu));
  const double viscosity = 2 * (3 * std::abs(phi) + 2 * std::abs(m.psi));
  alignas(64) double out[4][L];
  for (int l = 0; l < L; ++l) {
    double f00 = 0, f01 = 0, f02 = 0, f10 = 0, f11 = 0, f12 = 0, f20 = 0, f21 = 0, f22 = 0;
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      const double x0 = px[c][0][l], x1 = px[c][1][l], x2 = px[c][2][l];
      f00 += x0 * g0, f01 += x0 * g1, f02 += x0 * g2;
      f10 += x1 * g0, f11 += x1 * g1, f12 += x1 * g2;
      f20 += x2 * g0, f21 += x2 * g1, f22 += x2 * g2;
    }
    const double e00 = 0.5 * (f00 * f00 + f10 * f10 + f20 * f20 - 1);
    const double e11 = 0.5 * (f01 * f01 + f11 * f11 + f21 * f21 - 1);
    const double e22 = 0.5 * (f02 * f02 + f12 * f12 + f22 * f22 - 1);
    const double e01 = 0.5 * (f00 * f01 + f10 * f11 + f20 * f21);
    const double e02 = 0.5 * (f00 * f02 + f10 * f12 + f20 * f22);
    const double e12 = 0.5 * (f01 * f02 + f11 * f12 + f21 * f22);
    const double trE = e00 + e11 + e22;
    double s00 = lam * trE + twoMu * e00, s11 = lam * trE + twoMu * e11, s22 = lam * trE + twoMu * e22;
    double s01 = twoMu * e01, s02 = twoMu * e02, s12 = twoMu * e12;
    [[maybe_unused]] double rate2 = 0;  // |Fdot|_F^2
    if constexpr (Viscous) {
      double d00 = 0, d01 = 0, d02 = 0, d10 = 0, d11 = 0, d12 = 0, d20 = 0, d21 = 0, d22 = 0;
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) {
        const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
        const double v0 = pv[c][0][l], v1 = pv[c][1][l], v2 = pv[c][2][l];
        d00 += v0 * g0, d01 += v0 * g1, d02 += v0 * g2;
        d10 += v1 * g0, d11 += v1 * g1, d12 += v1 * g2;
        d20 += v2 * g0, d21 += v2 * g1, d22 += v2 * g2;
      }
      rate2 = d00 * d00 + d01 * d01 + d02 * d02 + d10 * d10 + d11 * d11 + d12 * d12 + d20 * d20 + d21 * d21 +
              d22 * d22;
      const double r00 = f00 * d00 + f10 * d10 + f20 * d20;
      const double r11 = f01 * d01 + f11 * d11 + f21 * d21;
      const double r22 = f02 * d02 + f12 * d12 + f22 * d22;
      const double r01 = f00 * d01 + f10 * d11 + f20 * d21, r10 = f01 * d00 + f11 * d10 + f21 * d20;
      const double r02 = f00 * d02 + f10 * d12 + f20 * d22, r20 = f02 * d00 + f12 * d10 + f22 * d20;
      const double r12 = f01 * d02 + f11 * d12 + f21 * d22, r21 = f02 * d01 + f12 * d11 + f22 * d21;
      const double trR = r00 + r11 + r22;
      s00 += phi * trR + twoPsi * r00;
      s11 += phi * trR + twoPsi * r11;
      s22 += phi * trR + twoPsi * r22;
      s01 += twoPsi * 0.5 * (r01 + r10);
      s02 += twoPsi * 0.5 * (r02 + r20);
      s12 += twoPsi * 0.5 * (r12 + r21);
    }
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
    sHi += 1e-12 * slack;
    sLo -= 1e-12 * slack;
    const double normF = std::sqrt(normF2);  // |F|_2
    const double tPlus = std::max(0.0, sHi), tMinus = std::max(0.0, -sLo);
    const double w = 0.25 * vol[l] * normF;
    const double p00 = 2 * s00, p11 = 2 * s11, p22 = 2 * s22, p01 = 2 * s01, p02 = 2 * s02, p12 = 2 * s12;
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      const double nb2 = g0 * g0 + g1 * g1 + g2 * g2;
      // q = beta^T sigma beta. With 0 <= sigma+ <= sigma + t- I (Loewner order),
      // |sigma+ b|^2 <= t+ b^T sigma+ b <= t+ (q + t- |b|^2), and likewise
      // |sigma- b|^2 <= t- (t+ |b|^2 - q).
      const double q = g0 * (p00 * g0 + p01 * g1 + p02 * g2) + g1 * (p01 * g0 + p11 * g1 + p12 * g2) +
                       g2 * (p02 * g0 + p12 * g1 + p22 * g2);
      const double qSlack = 1e-12 * (tPlus + tMinus) * nb2;  // rounding of q, far above it
      const double plus2 = std::min(tPlus * tPlus * nb2, tPlus * std::max(0.0, q + tMinus * nb2 + qSlack));
      const double minus2 = std::min(tMinus * tMinus * nb2, tMinus * std::max(0.0, tPlus * nb2 - q + qSlack));
      out[c][l] = w * (std::sqrt(plus2) + std::sqrt(minus2));
    }
  }

  const std::size_t first = b * L;
  const int real = static_cast<int>(std::min<std::size_t>(L, eb.elements - first));
  for (int l = 0; l < real; ++l)
    for (int c = 0; c < 4; ++c) cornerBound[(first + l) * 4 + c] = out[c][l];
}

template void blockedSeparationBound<true>(const ElementBlocks&, std::size_t, const Vec3*, const Vec3*,
                                           const Material&, double*);
template void blockedSeparationBound<false>(const ElementBlocks&, std::size_t, const Vec3*, const Vec3*,
                                            const Material&, double*);

}  // namespace fracture::sim
