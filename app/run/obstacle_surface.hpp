#pragma once
// Triangle meshes of the rigid obstacles (boxes, spheres, triangle meshes) at their
// current poses, tagged Obstacle, so the frames show what hits the bodies.
#include <vector>

#include "collide/rigid_contact.hpp"
#include "render/surface_mesh.hpp"

namespace fracture::app {

// `obstacles`: the world's rigid obstacles (WorldParts::obstacles, app/run/world_builder.hpp).
std::vector<render::SurfaceMesh> obstacleMeshes(const std::vector<collide::RigidContact*>& obstacles);

}  // namespace fracture::app
