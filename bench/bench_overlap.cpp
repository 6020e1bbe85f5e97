// Tet-tet overlap volume throughput (collide/overlap_volume.hpp): pairs per second for
// overlapping pairs (full clip), for pairs whose boxes overlap but a face plane separates
// them (face-axis early out), and for pairs with disjoint boxes (box early out). Also the
// half-space overlap and the node-penetration test, the ground and node alternatives.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

#include "collide/halfspace_overlap.hpp"
#include "collide/node_penetration.hpp"
#include "collide/contact_law.hpp"
#include "collide/overlap_volume.hpp"

namespace {

using fracture::collide::Tet;
using Eigen::Vector3d;

constexpr int kPairs = 4096;  // cycled through so branch predictors cannot learn one pair

struct Rng {
  std::mt19937_64 engine{12345};
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53; }
  Vector3d point(const Vector3d& centre, double h) {
    return centre + Vector3d(uniform(-h, h), uniform(-h, h), uniform(-h, h));
  }
};

Tet randomTet(Rng& rng, const Vector3d& centre, double h) {
  for (;;) {
    Tet t{rng.point(centre, h), rng.point(centre, h), rng.point(centre, h), rng.point(centre, h)};
    double edge = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edge = std::max(edge, (t[i] - t[j]).norm());
    if (std::abs(fracture::collide::sixSignedVolume(t)) / 6 >= 0.02 * edge * edge * edge) return t;
  }
}

enum class Kind { Overlapping, SeparatedByPlane, DisjointBoxes };

std::vector<std::pair<Tet, Tet>> makePairs(Kind kind) {
  Rng rng;
  std::vector<std::pair<Tet, Tet>> pairs;
  while (static_cast<int>(pairs.size()) < kPairs) {
    const Tet a = randomTet(rng, Vector3d::Zero(), 0.01);  // 1 cm tets, as in a real mesh
    const Vector3d c = kind == Kind::DisjointBoxes ? Vector3d(0.05, 0, 0) : rng.point(Vector3d::Zero(), 0.012);
    const Tet b = randomTet(rng, c, 0.01);
    const auto o = fracture::collide::intersectTets(a, b);
    const bool overlapping = o.relation != fracture::collide::TetRelation::Separated;
    if (kind == Kind::Overlapping && !overlapping) continue;
    if (kind == Kind::SeparatedByPlane && (overlapping || o.length_scale == 0)) continue;
    pairs.emplace_back(a, b);
  }
  return pairs;
}

void overlapPairs(benchmark::State& state, Kind kind) {
  const auto pairs = makePairs(kind);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ & (kPairs - 1)];
    benchmark::DoNotOptimize(fracture::collide::overlapVolume(a, b));
  }
  state.SetItemsProcessed(state.iterations());
}
void BM_OverlapVolume_Overlapping(benchmark::State& s) { overlapPairs(s, Kind::Overlapping); }
void BM_OverlapVolume_SeparatedByFacePlane(benchmark::State& s) { overlapPairs(s, Kind::SeparatedByPlane); }
void BM_OverlapVolume_DisjointBoxes(benchmark::State& s) { overlapPairs(s, Kind::DisjointBoxes); }
BENCHMARK(BM_OverlapVolume_Overlapping);
BENCHMARK(BM_OverlapVolume_SeparatedByFacePlane);
BENCHMARK(BM_OverlapVolume_DisjointBoxes);

// Overlap plus the contact law on the eight nodes (the potential law's exact gradient, as
// the run computes it): the whole per-pair narrow-phase cost.
void BM_OverlapPenalty_Overlapping(benchmark::State& state) {
  const auto pairs = makePairs(Kind::Overlapping);
  fracture::collide::ContactLawSettings law;
  law.stiffness = 1e9;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ & (kPairs - 1)];
    const fracture::collide::TetIntersection inter = fracture::collide::intersectTets(a, b);
    fracture::collide::ContactPatch patch;
    patch.volume = fracture::collide::overlapMoments(inter, a, b).volume;
    patch.dV = fracture::collide::overlapGradient(inter, a, b);
    benchmark::DoNotOptimize(fracture::collide::contactResponse(law, patch, 1e-6));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_OverlapPenalty_Overlapping);

void BM_HalfSpaceOverlap(benchmark::State& state) {
  Rng rng;
  std::vector<Tet> tets;
  for (int k = 0; k < kPairs; ++k) tets.push_back(randomTet(rng, Vector3d(0, 0, rng.uniform(-0.01, 0.01)), 0.01));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fracture::collide::halfSpaceOverlap(tets[i++ & (kPairs - 1)], Vector3d(0, 0, 1), 0.0));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_HalfSpaceOverlap);

void BM_NodePenetration(benchmark::State& state) {
  Rng rng;
  std::vector<std::pair<Vector3d, Tet>> cases;
  for (int k = 0; k < kPairs; ++k) cases.emplace_back(rng.point(Vector3d::Zero(), 0.01), randomTet(rng, Vector3d::Zero(), 0.01));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [x, t] = cases[i++ & (kPairs - 1)];
    benchmark::DoNotOptimize(fracture::collide::nodePenetration(x, t));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NodePenetration);

}  // namespace

BENCHMARK_MAIN();
