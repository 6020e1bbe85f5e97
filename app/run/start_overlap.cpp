#include "app/run/start_overlap.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>

#include "app/scene/scalar_number.hpp"
#include "collide/broad_phase.hpp"
#include "collide/overlap_volume.hpp"
#include "collide/triangle_mesh_distance.hpp"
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

// How deep a point (shape frame) lies inside a rigid shape, m (<= 0: outside or on it).
double depthInside(const collide::RigidShape& shape, const collide::TriangleMeshDistance* surface, const Vec3& y) {
  switch (shape.type) {
    case collide::RigidShape::Type::Sphere:
      return shape.radius - y.norm();
    case collide::RigidShape::Type::Box:
      return (shape.halfExtents - y.cwiseAbs()).minCoeff();
    case collide::RigidShape::Type::Mesh: {
      if (y.norm() > shape.radius) return 0.0;  // outside its bounding sphere: no query
      collide::TriangleMeshDistance::Hit hit;
      return surface && surface->nearest(y, hit) ? -hit.signedDistance : 0.0;
    }
  }
  return 0.0;
}

// Depth of each body's deepest node inside each rigid obstacle, at its pose at t = 0
// (the world is initialized, so each contact has placed its obstacle).
void requireOutsideObstacles(const Scene& scene, const sim::World& world,
                             const std::vector<collide::RigidContact*>& obstacles) {
  std::vector<std::size_t> specOf;  // scene.obstacles index of each rigid obstacle
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
    if (scene.obstacles[o].type != ObstacleSpec::Type::Plane) specOf.push_back(o);
  for (std::size_t k = 0; k < obstacles.size() && k < specOf.size(); ++k) {
    const collide::RigidShape& shape = obstacles[k]->settings().shape;
    const collide::RigidPose& pose = obstacles[k]->pose();
    std::unique_ptr<collide::TriangleMeshDistance> surface;
    if (shape.type == collide::RigidShape::Type::Mesh && shape.surface)  // reach: the whole shape
      surface = std::make_unique<collide::TriangleMeshDistance>(shape.surface->vertices, shape.surface->triangles,
                                                                2 * shape.radius);
    const Eigen::Matrix3d toShape = pose.orientation.toRotationMatrix().transpose();
    for (std::size_t b = 0; b < world.bodies.size(); ++b) {
      const sim::TetMesh& m = world.bodies[b].mesh;
      double depth = 0;
      for (const Vec3& x : m.world) depth = std::max(depth, depthInside(shape, surface.get(), toShape * (x - pose.position)));
      if (depth > 1e-9 * extent(m)) {
        const ObstacleSpec& o = scene.obstacles[specOf[k]];
        throw inputError(scene.bodies[b].where + ": body '" + scene.bodies[b].name + "' starts " +
                         shortNumber(depth) + " m deep in the obstacle '" + obstacles[k]->settings().name +
                         "' (obstacles[" + std::to_string(specOf[k]) + "], " + o.where +
                         "): place them apart (their positions)");
      }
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

void requireContactFreeStart(const Scene& scene, const sim::World& world,
                             const std::vector<collide::RigidContact*>& obstacles) {
  requireAbovePlanes(scene, world);
  requireOutsideObstacles(scene, world, obstacles);
  requireApart(scene, world);
}

}  // namespace fracture::app
