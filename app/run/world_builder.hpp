#pragma once
// Scene -> sim::World: meshes every body, places it, sets its initial velocity field,
// pins its fixed nodes and wires the obstacles in as external forces.
#include "app/scene/scene.hpp"
#include "sim/world.hpp"

namespace fracture::app {

struct BuildReport {
  std::vector<std::size_t> fixedNodes;  // per body
};

// A rigid obstacle's contact settings: the scene's gravity, and a mesh obstacle's
// closed surface read from its file (Error(Input) naming the file if it is not closed).
collide::RigidObstacleSettings rigidObstacleSettings(const ObstacleSpec& obstacle, const sim::Vec3& gravity);

sim::World buildWorld(const Scene& scene, BuildReport* report = nullptr);

}  // namespace fracture::app
