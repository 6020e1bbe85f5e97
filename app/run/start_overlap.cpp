#include "app/run/start_overlap.hpp"

#include <algorithm>
#include <map>
#include <numeric>

#include "app/scene/scalar_number.hpp"
#include "collide/broad_phase.hpp"
#include "collide/overlap_volume.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

double extent(const sim::TetMesh& m) {
  Vec3 lo = m.world[0], hi = m.world[0];
  for (const Vec3& x : m.world) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return (hi - lo).norm();
}

// Depth below each plane obstacle; rounding of the meshed coordinates is not depth.
void requireAbovePlanes(const Scene& scene, const sim::World& world) {
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
    const ObstacleSpec& plane = scene.obstacles[o];
    if (plane.type != ObstacleSpec::Type::Plane) continue;
    for (std::size_t b = 0; b < world.bodies.size(); ++b) {
      const sim::TetMesh& m = world.bodies[b].mesh;
      double depth = 0;
      for (const Vec3& x : m.world) depth = std::max(depth, plane.ground.offset - plane.ground.normal.dot(x));
      if (depth > 1e-9 * extent(m))
        throw inputError(scene.bodies[b].where + ": body '" + scene.bodies[b].name + "' starts " +
                         shortNumber(depth) + " m deep in the plane obstacles[" + std::to_string(o) + "] (" +
                         plane.where + "): place it on or above the plane (its position)");
    }
  }
}

double totalVolume(const sim::TetMesh& m) { return std::accumulate(m.volume.begin(), m.volume.end(), 0.0); }

// The exact overlap volume of every pair of elements of two different bodies.
void requireApart(const Scene& scene, const sim::World& world) {
  if (world.bodies.size() < 2) return;
  collide::BroadPhaseInput input;
  for (const sim::Body& body : world.bodies) {
    std::vector<int32_t> all(body.mesh.elements.size());
    std::iota(all.begin(), all.end(), 0);
    input.elements.push_back(std::move(all));
    input.selfContact.push_back(0);
  }
  collide::FclBroadPhase broad;
  std::map<std::pair<int32_t, int32_t>, double> overlap;  // (a, b) -> m^3
  for (const collide::CandidatePair& p : broad.findPairs(world.bodies, input, 0.0)) {
    const auto tet = [&](const collide::ElementRef& r) {
      const sim::TetMesh& m = world.bodies[r.body].mesh;
      const auto& e = m.elements[r.element];
      return collide::Tet{m.world[e[0]], m.world[e[1]], m.world[e[2]], m.world[e[3]]};
    };
    overlap[{p.a.body, p.b.body}] += collide::overlapVolume(tet(p.a), tet(p.b)).volume;
  }
  for (const auto& [pair, volume] : overlap) {
    const auto [a, b] = pair;
    const double smaller = std::min(totalVolume(world.bodies[a].mesh), totalVolume(world.bodies[b].mesh));
    if (!(volume > 1e-9 * smaller)) continue;  // touching faces: rounding
    throw inputError(scene.bodies[b].where + ": body '" + scene.bodies[b].name + "' starts inside body '" +
                     scene.bodies[a].name + "' (" + scene.bodies[a].where + "): they overlap by " +
                     shortNumber(volume) + " m^3, " + shortNumber(100 * volume / smaller) +
                     "% of the smaller: move them apart (their positions)");
  }
}

}  // namespace

void requireContactFreeStart(const Scene& scene, const sim::World& world) {
  requireAbovePlanes(scene, world);
  requireApart(scene, world);
}

}  // namespace fracture::app
