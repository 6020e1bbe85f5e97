#include "sim/damping_operator.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "sim/block_stress.hpp"
#include "sim/wide_vector_clones.hpp"
#include "sim/task_grain.hpp"

namespace fracture::sim {

namespace {

constexpr int L = kBlock;

// F of each lane by laneStress itself (the force pass's bits), the lane's moduli, and
// its corners' diagonal blocks of D (damping_operator.hpp).
[[gnu::always_inline]] inline void prepareBlock(const ElementBlocks& eb, std::size_t b, const Vec3* x,
                                                const Materials& m, const StressModuli& none, double* F,
                                                double* phi, double* twoPsi, double* cornerBlock) {
  const double* g = &eb.grad[b * 12 * L];
  const double* vol = &eb.volume[b * L];
  BlockCorners p;
  gatherBlockCorners<false>(eb, b, x, nullptr, p);
  const uint8_t* laneMaterial = &eb.material[b * L];
  const int real = realLanes(eb, b);
  alignas(64) double a[L], c[L], out[4][6][L];
  for (int l = 0; l < L; ++l) {
    const Material& mat = m[laneMaterial[l]];
    const bool pad = l >= real;
    phi[b * L + l] = pad ? 0 : mat.phi;
    twoPsi[b * L + l] = pad ? 0 : 2 * mat.psi;
    a[l] = pad ? 0 : mat.phi + mat.psi;
    c[l] = pad ? 0 : mat.psi;
  }
  double* f = &F[b * 9 * L];
  for (int l = 0; l < L; ++l) {
    const LaneStress s = laneStress<false>(g, p, l, none);
    const double f00 = s.f00, f01 = s.f01, f02 = s.f02, f10 = s.f10, f11 = s.f11, f12 = s.f12, f20 = s.f20,
                 f21 = s.f21, f22 = s.f22;
    f[0 * L + l] = f00, f[1 * L + l] = f01, f[2 * L + l] = f02;
    f[3 * L + l] = f10, f[4 * L + l] = f11, f[5 * L + l] = f12;
    f[6 * L + l] = f20, f[7 * L + l] = f21, f[8 * L + l] = f22;
    // F F^T, symmetric.
    const double q00 = f00 * f00 + f01 * f01 + f02 * f02, q11 = f10 * f10 + f11 * f11 + f12 * f12,
                 q22 = f20 * f20 + f21 * f21 + f22 * f22;
    const double q01 = f00 * f10 + f01 * f11 + f02 * f12, q02 = f00 * f20 + f01 * f21 + f02 * f22,
                 q12 = f10 * f20 + f11 * f21 + f12 * f22;
    for (int k = 0; k < 4; ++k) {
      const double g0 = g[(k * 3 + 0) * L + l], g1 = g[(k * 3 + 1) * L + l], g2 = g[(k * 3 + 2) * L + l];
      const double w0 = f00 * g0 + f01 * g1 + f02 * g2, w1 = f10 * g0 + f11 * g1 + f12 * g2,
                   w2 = f20 * g0 + f21 * g1 + f22 * g2;
      const double gg = c[l] * (g0 * g0 + g1 * g1 + g2 * g2);
      const double aw0 = a[l] * w0, aw1 = a[l] * w1, aw2 = a[l] * w2;
      out[k][0][l] = vol[l] * (aw0 * w0 + gg * q00), out[k][1][l] = vol[l] * (aw1 * w1 + gg * q11);
      out[k][2][l] = vol[l] * (aw2 * w2 + gg * q22), out[k][3][l] = vol[l] * (aw0 * w1 + gg * q01);
      out[k][4][l] = vol[l] * (aw0 * w2 + gg * q02), out[k][5][l] = vol[l] * (aw1 * w2 + gg * q12);
    }
  }
  for (int l = 0; l < real; ++l)
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 6; ++i) cornerBlock[((b * L + l) * 4 + k) * 6 + i] = out[k][i][l];
}

// -D p per corner for one block: the force kernel's viscousLane and laneCornerForces
// (block_stress.hpp) on the cached F, f_c = -vol F Sv g_c.
[[gnu::always_inline]] inline void applyBlock(const ElementBlocks& eb, std::size_t b, const double* F,
                                              const double* phi, const double* twoPsi, const Vec3* v,
                                              Vec3* cornerForce) {
  const double* g = &eb.grad[b * 12 * L];
  const double* vol = &eb.volume[b * L];
  const double* f = &F[b * 9 * L];
  const int32_t* node = &eb.node[b * 4 * L];
  alignas(64) double pv[4][3][L];
  for (int c = 0; c < 4; ++c)
    for (int l = 0; l < L; ++l) {
      const Vec3& q = v[node[c * L + l]];
      pv[c][0][l] = q[0], pv[c][1][l] = q[1], pv[c][2][l] = q[2];
    }
  alignas(64) double out[4][3][L];
  for (int l = 0; l < L; ++l) {
    const double f00 = f[0 * L + l], f01 = f[1 * L + l], f02 = f[2 * L + l], f10 = f[3 * L + l],
                 f11 = f[4 * L + l], f12 = f[5 * L + l], f20 = f[6 * L + l], f21 = f[7 * L + l],
                 f22 = f[8 * L + l];
    const double fr[9] = {f00, f01, f02, f10, f11, f12, f20, f21, f22};
    const ViscousLane vl = viscousLane<false>(g, pv, l, fr, phi[b * L + l], twoPsi[b * L + l]);
    const double v00 = vl.v00, v11 = vl.v11, v22 = vl.v22, v01 = vl.v01, v02 = vl.v02, v12 = vl.v12;
    // P = F Sv.
    const double p00 = f00 * v00 + f01 * v01 + f02 * v02, p01 = f00 * v01 + f01 * v11 + f02 * v12,
                 p02 = f00 * v02 + f01 * v12 + f02 * v22;
    const double p10 = f10 * v00 + f11 * v01 + f12 * v02, p11 = f10 * v01 + f11 * v11 + f12 * v12,
                 p12 = f10 * v02 + f11 * v12 + f12 * v22;
    const double p20 = f20 * v00 + f21 * v01 + f22 * v02, p21 = f20 * v01 + f21 * v11 + f22 * v12,
                 p22 = f20 * v02 + f21 * v12 + f22 * v22;
    const double P[9] = {p00, p01, p02, p10, p11, p12, p20, p21, p22};
    laneCornerForces(g, l, -vol[l], P, out);
  }
  const std::size_t first = b * L;
  const int real = realLanes(eb, b);
  for (int l = 0; l < real; ++l)
    for (int c = 0; c < 4; ++c) cornerForce[(first + l) * 4 + c] = Vec3(out[c][0][l], out[c][1][l], out[c][2][l]);
}

FRACTURE_WIDE_CLONES void prepareRange(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                       const Materials& m, double* F, double* phi, double* twoPsi,
                                       double* cornerBlock) {
  const Material elastic;  // laneStress's moduli: only its F is used
  const StressModuli none(elastic);
  for (std::size_t b = begin; b < end; ++b) prepareBlock(eb, b, x, m, none, F, phi, twoPsi, cornerBlock);
}

FRACTURE_WIDE_CLONES void applyRange(const ElementBlocks& eb, std::size_t begin, std::size_t end, const double* F,
                                     const double* phi, const double* twoPsi, const Vec3* v, Vec3* cornerForce) {
  for (std::size_t b = begin; b < end; ++b) applyBlock(eb, b, F, phi, twoPsi, v, cornerForce);
}

}  // namespace

void DampingOperator::prepare(const TetMesh& mesh, const Materials& m, const ElementBlocks& eb, double* cornerBlock) {
  F.resize(eb.blocks * 9 * L);
  phi.resize(eb.blocks * L);
  twoPsi.resize(eb.blocks * L);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, eb.blocks, blocksPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    prepareRange(eb, r.begin(), r.end(), mesh.world.data(), m, F.data(), phi.data(), twoPsi.data(), cornerBlock);
  });
}

void DampingOperator::apply(const ElementBlocks& eb, const Vec3* p, Vec3* cornerForce) const {
  // The same grain as the force pass (sim/task_grain.hpp).
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, eb.blocks, blocksPerTask()), [&](const tbb::blocked_range<std::size_t>& r) {
    applyRange(eb, r.begin(), r.end(), F.data(), phi.data(), twoPsi.data(), p, cornerForce);
  });
}

}  // namespace fracture::sim
