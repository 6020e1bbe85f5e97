#include "sim/blocked_force_kernel.hpp"

#include "sim/block_stress.hpp"
#include "sim/wide_vector_clones.hpp"

namespace fracture::sim {

namespace {

template <bool Viscous>
[[gnu::always_inline]] inline void blockForces(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v,
                                               const Material& m, Vec3* cornerForce, double* jacobian) {
  constexpr int L = kBlock;
  const double* g = &eb.grad[b * 12 * L];  // g[(c * 3 + axis) * L + lane]
  const double* vol = &eb.volume[b * L];
  BlockCorners p;
  gatherBlockCorners<Viscous>(eb, b, x, v, p);

  const StressModuli k(m);
  alignas(64) double out[4][3][L], det[L];
  for (int l = 0; l < L; ++l) {
    const LaneStress s = laneStress<Viscous>(g, p, l, k);
    // P = F S, then f_c = -vol P g_c (eq. 27).
    const double p00 = s.f00 * s.s00 + s.f01 * s.s01 + s.f02 * s.s02, p01 = s.f00 * s.s01 + s.f01 * s.s11 + s.f02 * s.s12,
                 p02 = s.f00 * s.s02 + s.f01 * s.s12 + s.f02 * s.s22;
    const double p10 = s.f10 * s.s00 + s.f11 * s.s01 + s.f12 * s.s02, p11 = s.f10 * s.s01 + s.f11 * s.s11 + s.f12 * s.s12,
                 p12 = s.f10 * s.s02 + s.f11 * s.s12 + s.f12 * s.s22;
    const double p20 = s.f20 * s.s00 + s.f21 * s.s01 + s.f22 * s.s02, p21 = s.f20 * s.s01 + s.f21 * s.s11 + s.f22 * s.s12,
                 p22 = s.f20 * s.s02 + s.f21 * s.s12 + s.f22 * s.s22;
    const double w = -vol[l];
    for (int c = 0; c < 4; ++c) {
      const double g0 = g[(c * 3 + 0) * L + l], g1 = g[(c * 3 + 1) * L + l], g2 = g[(c * 3 + 2) * L + l];
      out[c][0][l] = w * (p00 * g0 + p01 * g1 + p02 * g2);
      out[c][1][l] = w * (p10 * g0 + p11 * g1 + p12 * g2);
      out[c][2][l] = w * (p20 * g0 + p21 * g1 + p22 * g2);
    }
    det[l] = s.f00 * (s.f11 * s.f22 - s.f12 * s.f21) - s.f01 * (s.f10 * s.f22 - s.f12 * s.f20) +
             s.f02 * (s.f10 * s.f21 - s.f11 * s.f20);
  }

  const std::size_t first = b * L;
  const int real = realLanes(eb, b);
  for (int l = 0; l < real; ++l) {
    for (int c = 0; c < 4; ++c) cornerForce[(first + l) * 4 + c] = Vec3(out[c][0][l], out[c][1][l], out[c][2][l]);
    jacobian[first + l] = det[l];
  }
}

// One clone choice per range of blocks, not per block.
FRACTURE_WIDE_CLONES void viscousForces(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                        const Vec3* v, const Material& m, Vec3* cornerForce, double* jacobian) {
  for (std::size_t b = begin; b < end; ++b) blockForces<true>(eb, b, x, v, m, cornerForce, jacobian);
}
FRACTURE_WIDE_CLONES void elasticForces(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                        const Vec3* v, const Material& m, Vec3* cornerForce, double* jacobian) {
  for (std::size_t b = begin; b < end; ++b) blockForces<false>(eb, b, x, v, m, cornerForce, jacobian);
}

}  // namespace

void blockedElementForces(bool viscous, const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                          const Vec3* v, const Material& m, Vec3* cornerForce, double* jacobian) {
  if (viscous)
    viscousForces(eb, begin, end, x, v, m, cornerForce, jacobian);
  else
    elasticForces(eb, begin, end, x, v, m, cornerForce, jacobian);
}

}  // namespace fracture::sim
