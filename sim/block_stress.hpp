#pragma once
// What every blocked element pass starts from: a block's corner positions and
// velocities gathered into [corner][axis][lane] arrays, and per lane the deformation
// gradient F, the Green strain E and the second Piola stress S + Sv (eqs. 17-26,
// internal_force.hpp). The force kernel (blocked_force_kernel.cpp) and the separation
// screen (separation_bound.cpp) both use this one copy, so they round alike; it is
// inline so each lane loop still vectorizes as a whole.
#include <algorithm>

#include "sim/element_blocks.hpp"
#include "sim/material.hpp"

namespace fracture::sim {

// A block's corner data, lanes contiguous. `v` is filled only for viscous materials.
struct BlockCorners {
  alignas(64) double x[4][3][kBlock];
  alignas(64) double v[4][3][kBlock];
};

// The only indirect accesses of a blocked pass, kept out of the arithmetic loops.
template <bool Viscous>
[[gnu::always_inline]] inline void gatherBlockCorners(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v,
                               BlockCorners& out) {
  constexpr int L = kBlock;
  const int32_t* node = &eb.node[b * 4 * L];
  for (int c = 0; c < 4; ++c)
    for (int l = 0; l < L; ++l) {
      const Vec3& p = x[node[c * L + l]];
      out.x[c][0][l] = p[0];
      out.x[c][1][l] = p[1];
      out.x[c][2][l] = p[2];
      if constexpr (Viscous) {
        const Vec3& q = v[node[c * L + l]];
        out.v[c][0][l] = q[0];
        out.v[c][1][l] = q[1];
        out.v[c][2][l] = q[2];
      }
    }
}

// The material's constants in the form the lane math uses (lamNH: the stable
// Neo-Hookean lambda' = lambda + mu, material.hpp).
struct StressModuli {
  double lam, twoMu, phi, twoPsi, mu, lamNH;
  explicit StressModuli(const Material& m)
      : lam(m.lambda), twoMu(2 * m.mu), phi(m.phi), twoPsi(2 * m.psi), mu(m.mu), lamNH(m.lambda + m.mu) {}
};

// The stable Neo-Hookean second Piola stress handed to the fracture test is
// S = F^-1 P = mu I + (lambda' (J - 1) - mu) cof(F)^T cof(F) / J, exact for J >= this
// floor; below it (a tet pressed to a hundredth of its volume, flat or inverted) J is
// replaced by the floor, so S stays finite and the crushed direction reads compressive
// (the exact S flips to tension for J < 0). The force pass never uses S: it takes P
// directly, which needs no division.
inline constexpr double kStressJacobianFloor = 0.01;

// One lane's kinematics and stress. Symmetric tensors keep their six entries.
struct LaneStress {
  double f00, f01, f02, f10, f11, f12, f20, f21, f22;  // F
  double e00, e11, e22, e01, e02, e12;                 // E = (F^T F - I) / 2
  double s00, s11, s22, s01, s02, s12;                 // S + Sv
  double rate2;                                        // |Fdot|_F^2 (0 without viscosity)
  // Stable Neo-Hookean only: cof(F), J, the factor lambda' (J - 1) - mu of cof in P, and
  // the size of the largest term summed into S (for rounding bounds); Sv alone.
  double c00, c01, c02, c10, c11, c12, c20, c21, c22, j, coef, termScale;
  double v00, v11, v22, v01, v02, v12;
};

// The viscous stress of lane l (docs/method.md sec. 2): Fdot = sum_c v_c g_c^T,
// R = F^T Fdot, Sv = phi tr(R) I + 2 psi sym(R) (the paper's doubled strain rate), with
// |Fdot|_F^2 when WithRate. One law for the force kernel and the imex damping operator
// (damping_operator.cpp), so both give the same bits. f: F row-major.
struct ViscousLane {
  double v00, v11, v22, v01, v02, v12;
  double rate2;  // |Fdot|_F^2 (WithRate only)
};
template <bool WithRate>
[[gnu::always_inline]] inline ViscousLane viscousLane(const double* g, const double (&v)[4][3][kBlock], int l,
                                                      const double (&f)[9], double phi, double twoPsi) {
  constexpr int L = kBlock;
  const double f00 = f[0], f01 = f[1], f02 = f[2], f10 = f[3], f11 = f[4], f12 = f[5], f20 = f[6], f21 = f[7],
               f22 = f[8];
  double d00 = 0, d01 = 0, d02 = 0, d10 = 0, d11 = 0, d12 = 0, d20 = 0, d21 = 0, d22 = 0;
#pragma GCC unroll 4
  for (int c = 0; c < 4; ++c) {
    const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
    const double v0 = v[c][0][l], v1 = v[c][1][l], v2 = v[c][2][l];
    d00 += v0 * g0, d01 += v0 * g1, d02 += v0 * g2;
    d10 += v1 * g0, d11 += v1 * g1, d12 += v1 * g2;
    d20 += v2 * g0, d21 += v2 * g1, d22 += v2 * g2;
  }
  ViscousLane o;
  o.rate2 = 0;
  if constexpr (WithRate)
    o.rate2 = d00 * d00 + d01 * d01 + d02 * d02 + d10 * d10 + d11 * d11 + d12 * d12 + d20 * d20 + d21 * d21 +
              d22 * d22;
  const double r00 = f00 * d00 + f10 * d10 + f20 * d20;
  const double r11 = f01 * d01 + f11 * d11 + f21 * d21;
  const double r22 = f02 * d02 + f12 * d12 + f22 * d22;
  const double r01 = f00 * d01 + f10 * d11 + f20 * d21, r10 = f01 * d00 + f11 * d10 + f21 * d20;
  const double r02 = f00 * d02 + f10 * d12 + f20 * d22, r20 = f02 * d00 + f12 * d10 + f22 * d20;
  const double r12 = f01 * d02 + f11 * d12 + f21 * d22, r21 = f02 * d01 + f12 * d11 + f22 * d21;
  const double trR = r00 + r11 + r22;
  o.v00 = phi * trR + twoPsi * r00;
  o.v11 = phi * trR + twoPsi * r11;
  o.v22 = phi * trR + twoPsi * r22;
  o.v01 = twoPsi * 0.5 * (r01 + r10);
  o.v02 = twoPsi * 0.5 * (r02 + r20);
  o.v12 = twoPsi * 0.5 * (r12 + r21);
  return o;
}

// Eq. 27's corner forces of lane l, f_c = w P g_c (w = -vol; P = F S, row-major), into
// out[c][axis][l]: the one place both force passes write them.
[[gnu::always_inline]] inline void laneCornerForces(const double* g, int l, double w, const double (&P)[9],
                                                    double (&out)[4][3][kBlock]) {
  constexpr int L = kBlock;
  for (int c = 0; c < 4; ++c) {
    const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
    out[c][0][l] = w * (P[0] * g0 + P[1] * g1 + P[2] * g2);
    out[c][1][l] = w * (P[3] * g0 + P[4] * g1 + P[5] * g2);
    out[c][2][l] = w * (P[6] * g0 + P[7] * g1 + P[8] * g2);
  }
}

// g: the block's shape gradients, g[(c * 3 + axis) * kBlock + lane].
template <bool Viscous, ElasticModel Model = ElasticModel::StVenantKirchhoff>
[[gnu::always_inline]] inline LaneStress laneStress(const double* g, const BlockCorners& p, int l,
                                                    const StressModuli& k) {
  constexpr int L = kBlock;
  LaneStress o{};
  // F = sum_c x_c g_c^T (eqs. 17-23), written out so the caller's lane loop vectorizes.
  double f00 = 0, f01 = 0, f02 = 0, f10 = 0, f11 = 0, f12 = 0, f20 = 0, f21 = 0, f22 = 0;
#pragma GCC unroll 4
  for (int c = 0; c < 4; ++c) {
    const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
    const double x0 = p.x[c][0][l], x1 = p.x[c][1][l], x2 = p.x[c][2][l];
    f00 += x0 * g0, f01 += x0 * g1, f02 += x0 * g2;
    f10 += x1 * g0, f11 += x1 * g1, f12 += x1 * g2;
    f20 += x2 * g0, f21 += x2 * g1, f22 += x2 * g2;
  }
  // Green strain, symmetric.
  const double e00 = 0.5 * (f00 * f00 + f10 * f10 + f20 * f20 - 1);
  const double e11 = 0.5 * (f01 * f01 + f11 * f11 + f21 * f21 - 1);
  const double e22 = 0.5 * (f02 * f02 + f12 * f12 + f22 * f22 - 1);
  const double e01 = 0.5 * (f00 * f01 + f10 * f11 + f20 * f21);
  const double e02 = 0.5 * (f00 * f02 + f10 * f12 + f20 * f22);
  const double e12 = 0.5 * (f01 * f02 + f11 * f12 + f21 * f22);
  double s00, s11, s22, s01, s02, s12;
  if constexpr (Model == ElasticModel::StVenantKirchhoff) {
    const double trE = e00 + e11 + e22;
    s00 = k.lam * trE + k.twoMu * e00, s11 = k.lam * trE + k.twoMu * e11, s22 = k.lam * trE + k.twoMu * e22;
    s01 = k.twoMu * e01, s02 = k.twoMu * e02, s12 = k.twoMu * e12;
  } else {
    // cof(F) = dJ/dF; P = mu F + (lambda' (J - 1) - mu) cof (material.hpp).
    const double c00 = f11 * f22 - f12 * f21, c01 = f12 * f20 - f10 * f22, c02 = f10 * f21 - f11 * f20;
    const double c10 = f02 * f21 - f01 * f22, c11 = f00 * f22 - f02 * f20, c12 = f01 * f20 - f00 * f21;
    const double c20 = f01 * f12 - f02 * f11, c21 = f02 * f10 - f00 * f12, c22 = f00 * f11 - f01 * f10;
    const double j = f00 * c00 + f01 * c01 + f02 * c02;
    const double coef = k.lamNH * (j - 1) - k.mu;
    // S = mu I + coef cof^T cof / max(J, floor) (kStressJacobianFloor).
    const double q = coef / std::max(j, kStressJacobianFloor);
    const double a00 = c00 * c00 + c10 * c10 + c20 * c20, a11 = c01 * c01 + c11 * c11 + c21 * c21,
                 a22 = c02 * c02 + c12 * c12 + c22 * c22;
    const double a01 = c00 * c01 + c10 * c11 + c20 * c21, a02 = c00 * c02 + c10 * c12 + c20 * c22,
                 a12 = c01 * c02 + c11 * c12 + c21 * c22;
    s00 = k.mu + q * a00, s11 = k.mu + q * a11, s22 = k.mu + q * a22;
    s01 = q * a01, s02 = q * a02, s12 = q * a12;
    o.c00 = c00, o.c01 = c01, o.c02 = c02, o.c10 = c10, o.c11 = c11, o.c12 = c12, o.c20 = c20, o.c21 = c21,
    o.c22 = c22;
    o.j = j, o.coef = coef;
    o.termScale = k.mu + std::abs(q) * (a00 + a11 + a22);
  }
  double v00 = 0, v11 = 0, v22 = 0, v01 = 0, v02 = 0, v12 = 0;
  double rate2 = 0;
  if constexpr (Viscous) {
    const double fr[9] = {f00, f01, f02, f10, f11, f12, f20, f21, f22};
    const ViscousLane vl = viscousLane<true>(g, p.v, l, fr, k.phi, k.twoPsi);
    v00 = vl.v00, v11 = vl.v11, v22 = vl.v22, v01 = vl.v01, v02 = vl.v02, v12 = vl.v12;
    rate2 = vl.rate2;
    s00 += v00, s11 += v11, s22 += v22, s01 += v01, s02 += v02, s12 += v12;
  }
  o.v00 = v00, o.v11 = v11, o.v22 = v22, o.v01 = v01, o.v02 = v02, o.v12 = v12;
  o.f00 = f00, o.f01 = f01, o.f02 = f02, o.f10 = f10, o.f11 = f11, o.f12 = f12, o.f20 = f20, o.f21 = f21, o.f22 = f22;
  o.e00 = e00, o.e11 = e11, o.e22 = e22, o.e01 = e01, o.e02 = e02, o.e12 = e12;
  o.s00 = s00, o.s11 = s11, o.s22 = s22, o.s01 = s01, o.s02 = s02, o.s12 = s12;
  o.rate2 = rate2;
  return o;
}

// The force pass's output for lane l from its kinematics and stress: eq. 27's corner
// forces f_c = -vol P g_c into out[c][axis][l], and det F. P = F S for St.
// Venant-Kirchhoff; for the stable Neo-Hookean model P = mu F + (lambda' (J - 1) - mu)
// cof(F) + F Sv, which needs no division and is defined for any F. The force kernel
// (blocked_force_kernel.cpp) and the fracture screen (separation_bound.cpp, which
// evaluates the next step's force pass ahead of it) both call this one copy, so the
// forces the screen leaves for the next step are the kernel's bits.
template <bool Viscous, ElasticModel Model>
[[gnu::always_inline]] inline void laneForcePass(const double* g, int l, double vol, const LaneStress& s,
                                                 const StressModuli& k, double (&out)[4][3][kBlock], double& det) {
  double p00, p01, p02, p10, p11, p12, p20, p21, p22;
  if constexpr (Model == ElasticModel::StVenantKirchhoff) {
    p00 = s.f00 * s.s00 + s.f01 * s.s01 + s.f02 * s.s02, p01 = s.f00 * s.s01 + s.f01 * s.s11 + s.f02 * s.s12,
    p02 = s.f00 * s.s02 + s.f01 * s.s12 + s.f02 * s.s22;
    p10 = s.f10 * s.s00 + s.f11 * s.s01 + s.f12 * s.s02, p11 = s.f10 * s.s01 + s.f11 * s.s11 + s.f12 * s.s12,
    p12 = s.f10 * s.s02 + s.f11 * s.s12 + s.f12 * s.s22;
    p20 = s.f20 * s.s00 + s.f21 * s.s01 + s.f22 * s.s02, p21 = s.f20 * s.s01 + s.f21 * s.s11 + s.f22 * s.s12,
    p22 = s.f20 * s.s02 + s.f21 * s.s12 + s.f22 * s.s22;
  } else {
    p00 = k.mu * s.f00 + s.coef * s.c00, p01 = k.mu * s.f01 + s.coef * s.c01, p02 = k.mu * s.f02 + s.coef * s.c02;
    p10 = k.mu * s.f10 + s.coef * s.c10, p11 = k.mu * s.f11 + s.coef * s.c11, p12 = k.mu * s.f12 + s.coef * s.c12;
    p20 = k.mu * s.f20 + s.coef * s.c20, p21 = k.mu * s.f21 + s.coef * s.c21, p22 = k.mu * s.f22 + s.coef * s.c22;
    if constexpr (Viscous) {
      p00 += s.f00 * s.v00 + s.f01 * s.v01 + s.f02 * s.v02, p01 += s.f00 * s.v01 + s.f01 * s.v11 + s.f02 * s.v12,
          p02 += s.f00 * s.v02 + s.f01 * s.v12 + s.f02 * s.v22;
      p10 += s.f10 * s.v00 + s.f11 * s.v01 + s.f12 * s.v02, p11 += s.f10 * s.v01 + s.f11 * s.v11 + s.f12 * s.v12,
          p12 += s.f10 * s.v02 + s.f11 * s.v12 + s.f12 * s.v22;
      p20 += s.f20 * s.v00 + s.f21 * s.v01 + s.f22 * s.v02, p21 += s.f20 * s.v01 + s.f21 * s.v11 + s.f22 * s.v12,
          p22 += s.f20 * s.v02 + s.f21 * s.v12 + s.f22 * s.v22;
    }
  }
  const double P[9] = {p00, p01, p02, p10, p11, p12, p20, p21, p22};
  laneCornerForces(g, l, -vol, P, out);
  det = s.f00 * (s.f11 * s.f22 - s.f12 * s.f21) - s.f01 * (s.f10 * s.f22 - s.f12 * s.f20) +
        s.f02 * (s.f10 * s.f21 - s.f11 * s.f20);
}

// The number of real (not padding) elements in block b.
inline int realLanes(const ElementBlocks& eb, std::size_t b) {
  return static_cast<int>(std::min<std::size_t>(kBlock, eb.elements - b * kBlock));
}

// A block of a body with several materials runs once per distinct material among its
// real lanes, in lane order: run(material index, only), with only = -1 when every lane
// has that material (the whole block is kept), else the index whose lanes the run keeps.
// Both blocked kernels (forces, separation bound) walk their mixed blocks this way.
template <class Run>
[[gnu::always_inline]] inline void forEachLaneMaterial(const ElementBlocks& eb, std::size_t b, Run&& run) {
  const uint8_t* lane = &eb.material[b * kBlock];
  const int real = realLanes(eb, b);
  for (int l = 0; l < real; ++l) {
    bool first = true, uniform = true;  // the first lane of its material runs it
    for (int k = 0; k < l; ++k) first = first && lane[k] != lane[l];
    if (!first) continue;
    for (int k = 0; k < real; ++k) uniform = uniform && lane[k] == lane[l];
    run(lane[l], uniform ? -1 : int(lane[l]));
  }
}

}  // namespace fracture::sim
