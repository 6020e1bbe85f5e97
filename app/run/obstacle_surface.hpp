#pragma once
// Triangle meshes of the rigid obstacles (boxes, spheres, triangle meshes) at their
// current poses, tagged Obstacle, so the frames show what hits the bodies.
#include <vector>

#include "render/surface_mesh.hpp"
#include "sim/world.hpp"

namespace fracture::app {

std::vector<render::SurfaceMesh> obstacleMeshes(const sim::World& world);

}  // namespace fracture::app
