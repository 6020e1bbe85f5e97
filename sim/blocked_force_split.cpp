#include "sim/blocked_force_split.hpp"

#include <algorithm>
#include <cmath>

#include "sim/block_stress.hpp"
#include "sim/wide_vector_clones.hpp"

namespace fracture::sim {

namespace {

constexpr int L = kBlock;

// A symmetric 3x3 per lane, entries 00 11 22 01 02 12, and its eigenvectors V (row-major).
struct JacobiLanes {
  alignas(64) double a[6][L];
  alignas(64) double v[9][L];
  alignas(64) double tol[L];
};

constexpr int sym(int i, int j) { return i == j ? i : (i + j == 1 ? 3 : (i + j == 2 ? 4 : 5)); }

// One Jacobi rotation in the (P, Q) plane of every lane (Golub and Van Loan, sym.schur2):
// t = tan(theta) the smaller root of t^2 + 2 tau t - 1 = 0, tau = (a_qq - a_pp) / (2 a_pq),
// written 2 a_pq sgn(d) / (|d| + sqrt(d^2 + 4 a_pq^2)), d = a_qq - a_pp, which cannot
// overflow. Skipped lanes keep their entries by a select: bit for bit unchanged.
template <int P, int Q>
[[gnu::always_inline]] inline void rotate(JacobiLanes& j) {
  constexpr int R = 3 - P - Q;
  constexpr int pp = sym(P, P), qq = sym(Q, Q), pq = sym(P, Q), rp = sym(R, P), rq = sym(R, Q);
  for (int l = 0; l < L; ++l) {
    const double app = j.a[pp][l], aqq = j.a[qq][l], apq = j.a[pq][l], arp = j.a[rp][l], arq = j.a[rq][l];
    const bool rot = std::abs(apq) > j.tol[l];
    const double d = aqq - app;
    const double num = d < 0 ? -2 * apq : 2 * apq;
    const double den = std::abs(d) + std::sqrt(d * d + 4 * apq * apq);
    const double t = rot ? num / (rot ? den : 1.0) : 0.0;
    const double c = 1 / std::sqrt(1 + t * t), s = t * c;
    j.a[pp][l] = rot ? app - t * apq : app;
    j.a[qq][l] = rot ? aqq + t * apq : aqq;
    j.a[pq][l] = rot ? 0.0 : apq;
    j.a[rp][l] = rot ? c * arp - s * arq : arp;
    j.a[rq][l] = rot ? s * arp + c * arq : arq;
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) {
      const double vkp = j.v[k * 3 + P][l], vkq = j.v[k * 3 + Q][l];
      j.v[k * 3 + P][l] = rot ? c * vkp - s * vkq : vkp;
      j.v[k * 3 + Q][l] = rot ? s * vkp + c * vkq : vkq;
    }
  }
}

// Cyclic sweeps until no lane has an off-diagonal entry above its tolerance (a lane that
// has none skips every later rotation exactly, so its result does not depend on the
// others). Returns the sweeps run.
[[gnu::always_inline]] inline int jacobiSweeps(JacobiLanes& j) {
  int sweeps = 0;
  for (; sweeps < kJacobiMaxSweeps; ++sweeps) {
    bool any = false;
    for (int l = 0; l < L; ++l)
      any |= (std::abs(j.a[3][l]) > j.tol[l]) | (std::abs(j.a[4][l]) > j.tol[l]) | (std::abs(j.a[5][l]) > j.tol[l]);
    if (!any) break;
    rotate<0, 1>(j);
    rotate<0, 2>(j);
    rotate<1, 2>(j);
  }
  return sweeps;
}

[[gnu::always_inline]] inline void startJacobi(JacobiLanes& j, int l, double a00, double a11, double a22, double a01,
                                               double a02, double a12) {
  j.a[0][l] = a00, j.a[1][l] = a11, j.a[2][l] = a22, j.a[3][l] = a01, j.a[4][l] = a02, j.a[5][l] = a12;
  for (int k = 0; k < 9; ++k) j.v[k][l] = k % 4 == 0 ? 1.0 : 0.0;
  j.tol[l] = kJacobiTolerance *
             std::sqrt(a00 * a00 + a11 * a11 + a22 * a22 + 2 * (a01 * a01 + a02 * a02 + a12 * a12));
}

// Up to kBlock elements of one material: gather, stress, split, forces.
template <bool Viscous, ElasticModel Model>
[[gnu::always_inline]] inline void splitGroup(const TetMesh& mesh, const StressModuli& k, const int32_t* el, int real,
                                              std::size_t first, bool byElement, Vec3* tensile, Vec3* compressive,
                                              CornerOuter* outer) {
  alignas(64) double g[12 * L], vol[L];
  BlockCorners p;
  for (int l = 0; l < L; ++l) {
    const int32_t e = el[std::min(l, real - 1)];  // padding lanes repeat the last element
    const ShapeGradients& beta = mesh.beta[e];
    vol[l] = mesh.volume[e];
    for (int c = 0; c < 4; ++c) {
      const int32_t n = mesh.elements[e][c];
      for (int a = 0; a < 3; ++a) {
        g[(c * 3 + a) * L + l] = beta(c, a);
        p.x[c][a][l] = mesh.world[n][a];
        if constexpr (Viscous) p.v[c][a][l] = mesh.velocity[n][a];
      }
    }
  }
  JacobiLanes j;
  alignas(64) double f[9][L], fs[9][L];
  for (int l = 0; l < L; ++l) {
    const LaneStress st = laneStress<Viscous, Model>(g, p, l, k);
    f[0][l] = st.f00, f[1][l] = st.f01, f[2][l] = st.f02, f[3][l] = st.f10, f[4][l] = st.f11, f[5][l] = st.f12;
    f[6][l] = st.f20, f[7][l] = st.f21, f[8][l] = st.f22;
    // F S: the screen's operations for its corner forces (separation_bound.cpp).
    fs[0][l] = st.f00 * st.s00 + st.f01 * st.s01 + st.f02 * st.s02;
    fs[1][l] = st.f00 * st.s01 + st.f01 * st.s11 + st.f02 * st.s12;
    fs[2][l] = st.f00 * st.s02 + st.f01 * st.s12 + st.f02 * st.s22;
    fs[3][l] = st.f10 * st.s00 + st.f11 * st.s01 + st.f12 * st.s02;
    fs[4][l] = st.f10 * st.s01 + st.f11 * st.s11 + st.f12 * st.s12;
    fs[5][l] = st.f10 * st.s02 + st.f11 * st.s12 + st.f12 * st.s22;
    fs[6][l] = st.f20 * st.s00 + st.f21 * st.s01 + st.f22 * st.s02;
    fs[7][l] = st.f20 * st.s01 + st.f21 * st.s11 + st.f22 * st.s12;
    fs[8][l] = st.f20 * st.s02 + st.f21 * st.s12 + st.f22 * st.s22;
    // The paper's stress sigma = 2 (S + Sv) (internal_force.hpp).
    startJacobi(j, l, 2 * st.s00, 2 * st.s11, 2 * st.s22, 2 * st.s01, 2 * st.s02, 2 * st.s12);
  }
  jacobiSweeps(j);
  alignas(64) double tp[4][3][L], cp[4][3][L];
  for (int l = 0; l < L; ++l) {
    // sigma+ = sum_i max(0, v_i) n_i n_i^T, n_i the columns of V.
    const double w0 = std::max(0.0, j.a[0][l]), w1 = std::max(0.0, j.a[1][l]), w2 = std::max(0.0, j.a[2][l]);
    double sp[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        sp[r][c] = w0 * j.v[r * 3 + 0][l] * j.v[c * 3 + 0][l] + w1 * j.v[r * 3 + 1][l] * j.v[c * 3 + 1][l] +
                   w2 * j.v[r * 3 + 2][l] * j.v[c * 3 + 2][l];
    double t[9];  // F sigma+
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        t[r * 3 + c] = f[r * 3 + 0][l] * sp[0][c] + f[r * 3 + 1][l] * sp[1][c] + f[r * 3 + 2][l] * sp[2][c];
    const double halfVol = 0.5 * vol[l];
#pragma GCC unroll 4
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      for (int r = 0; r < 3; ++r) {
        // eq. 27 with sigma+: f+ = -(vol/2) F sigma+ beta; f = -vol F S beta as the screen has it.
        const double plus = -halfVol * (t[r * 3 + 0] * g0 + t[r * 3 + 1] * g1 + t[r * 3 + 2] * g2);
        const double total = -vol[l] * (fs[r * 3 + 0][l] * g0 + fs[r * 3 + 1][l] * g1 + fs[r * 3 + 2][l] * g2);
        tp[c][r][l] = plus;
        cp[c][r][l] = total - plus;
      }
    }
  }
  for (int l = 0; l < real; ++l) {
    const std::size_t i = byElement ? std::size_t(el[l]) : first + l;
    for (int c = 0; c < 4; ++c) {
      tensile[i * 4 + c] = Vec3(tp[c][0][l], tp[c][1][l], tp[c][2][l]);
      compressive[i * 4 + c] = Vec3(cp[c][0][l], cp[c][1][l], cp[c][2][l]);
    }
  }
  if (!outer) return;
  // m(f+) - m(f-) per corner (eq. 32's terms), lane by lane.
  constexpr int kRow[6] = {0, 1, 2, 0, 0, 1}, kCol[6] = {0, 1, 2, 1, 2, 2};
  alignas(64) double op[4][6][L], tn[4][L];
#pragma GCC unroll 4
  for (int c = 0; c < 4; ++c)
    for (int l = 0; l < L; ++l) {
      const double t0 = tp[c][0][l], t1 = tp[c][1][l], t2 = tp[c][2][l];
      const double c0 = cp[c][0][l], c1 = cp[c][1][l], c2 = cp[c][2][l];
      const double nt = std::sqrt(t0 * t0 + t1 * t1 + t2 * t2), nc = std::sqrt(c0 * c0 + c1 * c1 + c2 * c2);
      const double dt = nt > 0 ? nt : 1.0, dc = nc > 0 ? nc : 1.0;  // no division by 0 in a dropped lane
      const double tv[3] = {t0, t1, t2}, cv[3] = {c0, c1, c2};
#pragma GCC unroll 6
      for (int e = 0; e < 6; ++e) {
        const double a = nt > 0 ? (tv[kRow[e]] * tv[kCol[e]]) / dt : 0.0;
        const double b = nc > 0 ? (cv[kRow[e]] * cv[kCol[e]]) / dc : 0.0;
        op[c][e][l] = a - b;
      }
      tn[c][l] = nt;
    }
  for (int l = 0; l < real; ++l) {
    const std::size_t i = byElement ? std::size_t(el[l]) : first + l;
    for (int c = 0; c < 4; ++c) {
      CornerOuter& o = outer[i * 4 + c];
      for (int e = 0; e < 6; ++e) o.entry[e] = op[c][e][l];
      o.tensileNorm = tn[c][l];
    }
  }
}

#define FRACTURE_SPLIT_RANGE(name, viscous, model)                                                                 \
  FRACTURE_WIDE_CLONES void name(const TetMesh& mesh, const Material& m, const int32_t* el, std::size_t count,      \
                                 bool byElement, Vec3* tensile, Vec3* compressive, CornerOuter* outer) {            \
    const StressModuli k(m);                                                                                       \
    for (std::size_t i = 0; i < count; i += L)                                                                     \
      splitGroup<viscous, model>(mesh, k, el + i, int(std::min<std::size_t>(L, count - i)), i, byElement, tensile, \
                                 compressive, outer);                                                              \
  }
FRACTURE_SPLIT_RANGE(viscousSplit, true, ElasticModel::StVenantKirchhoff)
FRACTURE_SPLIT_RANGE(elasticSplit, false, ElasticModel::StVenantKirchhoff)
FRACTURE_SPLIT_RANGE(viscousNeoHookeanSplit, true, ElasticModel::StableNeoHookean)
FRACTURE_SPLIT_RANGE(elasticNeoHookeanSplit, false, ElasticModel::StableNeoHookean)
#undef FRACTURE_SPLIT_RANGE

FRACTURE_WIDE_CLONES int jacobiOne(JacobiLanes& j) { return jacobiSweeps(j); }

}  // namespace

void blockedForceSplit(const TetMesh& mesh, const Material& material, bool viscous, const int32_t* elements,
                       std::size_t count, bool byElement, Vec3* tensile, Vec3* compressive, CornerOuter* outer) {
  if (count == 0) return;
  const bool nh = material.model == ElasticModel::StableNeoHookean;
  if (viscous)
    (nh ? viscousNeoHookeanSplit : viscousSplit)(mesh, material, elements, count, byElement, tensile, compressive,
                                                 outer);
  else
    (nh ? elasticNeoHookeanSplit : elasticSplit)(mesh, material, elements, count, byElement, tensile, compressive,
                                                 outer);
}

void jacobiEigen(const Mat3& a, Vec3& values, Mat3& vectors, int& sweeps) {
  JacobiLanes j;
  for (int l = 0; l < L; ++l) startJacobi(j, l, a(0, 0), a(1, 1), a(2, 2), a(0, 1), a(0, 2), a(1, 2));
  sweeps = jacobiOne(j);
  for (int i = 0; i < 3; ++i) values[i] = j.a[i][0];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) vectors(r, c) = j.v[r * 3 + c][0];
}

}  // namespace fracture::sim
