#include "sim/blocked_force_kernel.hpp"

#include "sim/block_stress.hpp"
#include "sim/wide_vector_clones.hpp"

namespace fracture::sim {

namespace {

template <bool Viscous, ElasticModel Model>
[[gnu::always_inline]] inline void blockForces(const ElementBlocks& eb, std::size_t b, const Vec3* x, const Vec3* v,
                                               const Material& m, Vec3* cornerForce, double* jacobian,
                                               int onlyMaterial = -1) {
  constexpr int L = kBlock;
  const double* g = &eb.grad[b * 12 * L];  // g[(c * 3 + axis) * L + lane]
  const double* vol = &eb.volume[b * L];
  BlockCorners p;
  gatherBlockCorners<Viscous>(eb, b, x, v, p);

  const StressModuli k(m);
  alignas(64) double out[4][3][L], det[L];
  for (int l = 0; l < L; ++l) {
    const LaneStress s = laneStress<Viscous, Model>(g, p, l, k);
    laneForcePass<Viscous, Model>(g, l, vol[l], s, k, out, det[l]);
  }

  const std::size_t first = b * L;
  const int real = realLanes(eb, b);
  const uint8_t* laneMaterial = &eb.material[b * L];
  for (int l = 0; l < real; ++l) {
    if (onlyMaterial >= 0 && laneMaterial[l] != onlyMaterial) continue;
    for (int c = 0; c < 4; ++c) cornerForce[(first + l) * 4 + c] = Vec3(out[c][0][l], out[c][1][l], out[c][2][l]);
    jacobian[first + l] = det[l];
  }
}

// One clone choice per range of blocks, not per block (plain functions: GCC's
// target_clones does not take templates).
#define FRACTURE_RANGE_FORCES(name, viscous, model)                                                              \
  FRACTURE_WIDE_CLONES void name(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,     \
                                 const Vec3* v, const Material& m, Vec3* cornerForce, double* jacobian) {        \
    for (std::size_t b = begin; b < end; ++b) blockForces<viscous, model>(eb, b, x, v, m, cornerForce, jacobian); \
  }
FRACTURE_RANGE_FORCES(viscousForces, true, ElasticModel::StVenantKirchhoff)
FRACTURE_RANGE_FORCES(elasticForces, false, ElasticModel::StVenantKirchhoff)
FRACTURE_RANGE_FORCES(viscousNeoHookeanForces, true, ElasticModel::StableNeoHookean)
FRACTURE_RANGE_FORCES(elasticNeoHookeanForces, false, ElasticModel::StableNeoHookean)
#undef FRACTURE_RANGE_FORCES

// Several materials: each block once per distinct material of its lanes (one run for
// the blocks inside one material, which the locality order makes most of them).
template <bool Viscous>
[[gnu::always_inline]] inline void mixedRange(const ElementBlocks& eb, std::size_t begin, std::size_t end,
                                              const Vec3* x, const Vec3* v, const Materials& m, Vec3* cornerForce,
                                              double* jacobian) {
  for (std::size_t b = begin; b < end; ++b)
    forEachLaneMaterial(eb, b, [&](std::size_t material, int only) {
      const Material& mat = m[material];
      if (mat.model == ElasticModel::StableNeoHookean)
        blockForces<Viscous, ElasticModel::StableNeoHookean>(eb, b, x, v, mat, cornerForce, jacobian, only);
      else
        blockForces<Viscous, ElasticModel::StVenantKirchhoff>(eb, b, x, v, mat, cornerForce, jacobian, only);
    });
}
FRACTURE_WIDE_CLONES void viscousMixedForces(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                             const Vec3* v, const Materials& m, Vec3* cornerForce, double* jacobian) {
  mixedRange<true>(eb, begin, end, x, v, m, cornerForce, jacobian);
}
FRACTURE_WIDE_CLONES void elasticMixedForces(const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                                             const Vec3* v, const Materials& m, Vec3* cornerForce, double* jacobian) {
  mixedRange<false>(eb, begin, end, x, v, m, cornerForce, jacobian);
}

}  // namespace

void blockedElementForces(bool viscous, const ElementBlocks& eb, std::size_t begin, std::size_t end, const Vec3* x,
                          const Vec3* v, const Materials& mats, Vec3* cornerForce, double* jacobian) {
  if (!mats.single()) {
    (viscous ? viscousMixedForces : elasticMixedForces)(eb, begin, end, x, v, mats, cornerForce, jacobian);
    return;
  }
  const Material& m = mats[0];
  const bool nh = m.model == ElasticModel::StableNeoHookean;
  if (viscous)
    (nh ? viscousNeoHookeanForces : viscousForces)(eb, begin, end, x, v, m, cornerForce, jacobian);
  else
    (nh ? elasticNeoHookeanForces : elasticForces)(eb, begin, end, x, v, m, cornerForce, jacobian);
}

}  // namespace fracture::sim
