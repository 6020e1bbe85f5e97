#include "sim/blocked_force_kernel.hpp"

namespace fracture::sim {

template <bool Viscous>
void blockedElementForces(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v, const Material& m,
                          Vec3* cornerForce, double* jacobian) {
  constexpr int L = kBlock;
  const int32_t* node = &eb.node[b * 4 * L];
  const double* g = &eb.grad[b * 12 * L];  // g[(c * 3 + axis) * L + lane]
  const double* vol = &eb.volume[b * L];

  // Gather: the only indirect accesses, kept out of the arithmetic loops.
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
  alignas(64) double out[4][3][L], det[L];
  for (int l = 0; l < L; ++l) {
    // F = sum_c x_c g_c^T (eqs. 17-23), written out so this whole loop vectorizes.
    double f00 = 0, f01 = 0, f02 = 0, f10 = 0, f11 = 0, f12 = 0, f20 = 0, f21 = 0, f22 = 0;
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      const double x0 = px[c][0][l], x1 = px[c][1][l], x2 = px[c][2][l];
      f00 += x0 * g0, f01 += x0 * g1, f02 += x0 * g2;
      f10 += x1 * g0, f11 += x1 * g1, f12 += x1 * g2;
      f20 += x2 * g0, f21 += x2 * g1, f22 += x2 * g2;
    }
    // Green strain E = (F^T F - I) / 2, symmetric.
    const double e00 = 0.5 * (f00 * f00 + f10 * f10 + f20 * f20 - 1);
    const double e11 = 0.5 * (f01 * f01 + f11 * f11 + f21 * f21 - 1);
    const double e22 = 0.5 * (f02 * f02 + f12 * f12 + f22 * f22 - 1);
    const double e01 = 0.5 * (f00 * f01 + f10 * f11 + f20 * f21);
    const double e02 = 0.5 * (f00 * f02 + f10 * f12 + f20 * f22);
    const double e12 = 0.5 * (f01 * f02 + f11 * f12 + f21 * f22);
    const double trE = e00 + e11 + e22;
    double s00 = lam * trE + twoMu * e00, s11 = lam * trE + twoMu * e11, s22 = lam * trE + twoMu * e22;
    double s01 = twoMu * e01, s02 = twoMu * e02, s12 = twoMu * e12;
    if constexpr (Viscous) {
      // Fdot = sum_c v_c g_c^T; Edot = sym(F^T Fdot).
      double d00 = 0, d01 = 0, d02 = 0, d10 = 0, d11 = 0, d12 = 0, d20 = 0, d21 = 0, d22 = 0;
      for (int c = 0; c < 4; ++c) {
        const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
        const double v0 = pv[c][0][l], v1 = pv[c][1][l], v2 = pv[c][2][l];
        d00 += v0 * g0, d01 += v0 * g1, d02 += v0 * g2;
        d10 += v1 * g0, d11 += v1 * g1, d12 += v1 * g2;
        d20 += v2 * g0, d21 += v2 * g1, d22 += v2 * g2;
      }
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
    // P = F S, then f_c = -vol P g_c (eq. 27).
    const double p00 = f00 * s00 + f01 * s01 + f02 * s02, p01 = f00 * s01 + f01 * s11 + f02 * s12,
                 p02 = f00 * s02 + f01 * s12 + f02 * s22;
    const double p10 = f10 * s00 + f11 * s01 + f12 * s02, p11 = f10 * s01 + f11 * s11 + f12 * s12,
                 p12 = f10 * s02 + f11 * s12 + f12 * s22;
    const double p20 = f20 * s00 + f21 * s01 + f22 * s02, p21 = f20 * s01 + f21 * s11 + f22 * s12,
                 p22 = f20 * s02 + f21 * s12 + f22 * s22;
    const double w = -vol[l];
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      out[c][0][l] = w * (p00 * g0 + p01 * g1 + p02 * g2);
      out[c][1][l] = w * (p10 * g0 + p11 * g1 + p12 * g2);
      out[c][2][l] = w * (p20 * g0 + p21 * g1 + p22 * g2);
    }
    det[l] = f00 * (f11 * f22 - f12 * f21) - f01 * (f10 * f22 - f12 * f20) + f02 * (f10 * f21 - f11 * f20);
  }

  const std::size_t first = b * L;
  const int real = static_cast<int>(std::min<std::size_t>(L, eb.elements - first));
  for (int l = 0; l < real; ++l) {
    for (int c = 0; c < 4; ++c) cornerForce[(first + l) * 4 + c] = Vec3(out[c][0][l], out[c][1][l], out[c][2][l]);
    jacobian[first + l] = det[l];
  }
}

template void blockedElementForces<true>(const ElementBlocks&, std::size_t, const Vec3*, const Vec3*, const Material&,
                                         Vec3*, double*);
template void blockedElementForces<false>(const ElementBlocks&, std::size_t, const Vec3*, const Vec3*, const Material&,
                                          Vec3*, double*);

}  // namespace fracture::sim
