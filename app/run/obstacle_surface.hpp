#pragma once
// Triangle meshes of the rigid obstacles (boxes, spheres, triangle meshes) at their
// current poses, tagged Obstacle, so the frames show what hits the bodies.
#include <vector>

#include "collide/rigid_contact.hpp"
#include "render/surface_mesh.hpp"

namespace fracture::app {

// One obstacle's mesh in its own frame (tagged Obstacle); `fracture render` reads these
// back from the run's obstacles.ply (app/run/render_manifest.hpp).
render::SurfaceMesh obstacleShape(const collide::RigidShape& shape);
// The shape moved to a pose (world from shape), in float as every frame draws it: the
// one placement the run's frames and `fracture render` share.
render::SurfaceMesh placedObstacle(render::SurfaceMesh shape, const sim::Vec3& position,
                                   const Eigen::Quaterniond& orientation);
// `obstacles`: the world's rigid obstacles (WorldParts::obstacles, app/run/world_builder.hpp).
std::vector<render::SurfaceMesh> obstacleMeshes(const std::vector<collide::RigidContact*>& obstacles);

}  // namespace fracture::app
