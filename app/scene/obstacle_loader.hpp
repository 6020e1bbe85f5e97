#pragma once
// The scene's `obstacles` list (ground planes; rigid boxes, spheres and closed triangle
// meshes: static, scripted or dynamic) and its `contact` section (body-body and
// fragment-fragment contact), parsed into the specs of app/scene/obstacle_spec.hpp.
// Errors name file:line:column, the key, what was expected and what was found; unknown
// keys are errors.
#include <string>
#include <vector>

#include "app/scene/obstacle_spec.hpp"
#include "app/scene/yaml_reader.hpp"

namespace fracture::app {

// Reads `obstacles` (a sequence, optional) and `contact` (a mapping, optional) from the
// scene's root mapping, marking both keys as read. `gravity` (the scene's, m/s^2) drives
// dynamic obstacles and sets a pendulum's rate. More than `maxObstacles` (limits.
// max_obstacles) is refused before any is read: each is a contact stage of every step.
void loadObstacles(MapReader& root, const sim::Vec3& gravity, std::size_t maxObstacles,
                   std::vector<ObstacleSpec>& obstacles,
                   ContactSpec& contact);

}  // namespace fracture::app
