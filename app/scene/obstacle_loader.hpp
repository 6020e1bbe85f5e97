#pragma once
// The scene's `obstacles` list (ground planes; rigid boxes, spheres and closed triangle
// meshes: static, scripted or dynamic) and its `contact` section (body-body and
// fragment-fragment contact), parsed into typed specs. Errors name file:line:column, the key, what was expected and
// what was found; unknown keys are errors.
#include <string>
#include <vector>

#include "app/scene/yaml_reader.hpp"
#include "collide/ground_contact.hpp"
#include "collide/rigid_contact.hpp"
#include "collide/tet_contact.hpp"

namespace fracture::app {

struct ObstacleSpec {
  enum class Type { Plane, Box, Sphere, Mesh } type = Type::Plane;
  collide::GroundSettings ground;         // Plane
  collide::RigidObstacleSettings rigid;   // Box, Sphere, Mesh (gravity is the scene's, set when wired)
  std::string where;
};

struct ContactSpec {
  collide::TetContactSettings settings;
  std::string where;  // of the `contact` section, empty when absent
};

// Reads `obstacles` (a sequence, optional) and `contact` (a mapping, optional) from the
// scene's root mapping, marking both keys as read. `gravity` (the scene's, m/s^2) drives
// dynamic obstacles and sets a pendulum's rate.
void loadObstacles(MapReader& root, const sim::Vec3& gravity, std::vector<ObstacleSpec>& obstacles,
                   ContactSpec& contact);

}  // namespace fracture::app
