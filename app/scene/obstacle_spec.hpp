#pragma once
// The scene's obstacles (ground planes; rigid boxes, spheres and closed triangle meshes:
// static, scripted or dynamic) and its body-body contact settings, as typed specs
// (read by app/scene/obstacle_loader.hpp).
#include <string>

#include "collide/ground_contact.hpp"
#include "collide/rigid_contact.hpp"
#include "collide/tet_contact.hpp"

namespace fracture::app {

struct ObstacleSpec {
  enum class Type { Plane, Box, Sphere, Mesh } type = Type::Plane;
  collide::GroundSettings ground;         // Plane
  // Box, Sphere, Mesh (gravity is the scene's, and a mesh's surface is read from
  // surfacePath, when the world is built: app/run/world_builder.hpp)
  collide::RigidObstacleSettings rigid;
  std::string surfacePath;                // Mesh: a closed .stl or .obj surface, resolved
  double surfaceScale = 1;                // Mesh: factor applied to its coordinates
  std::string where;
};

struct ContactSpec {
  collide::TetContactSettings settings;
  std::string where;  // of the `contact` section, empty when absent
};

}  // namespace fracture::app
