#pragma once
// Bodies that start inside a plane, box, sphere or mesh obstacle or inside each other,
// refused before the first step. The penalty forces of such a start are not a collision the step can
// resolve: a slab 1.4 mm into the floor gained about 3 kJ, and the stability monitor
// then advised a smaller step, which never helps.
#include "app/scene/scene.hpp"
#include "collide/rigid_contact.hpp"
#include "sim/world.hpp"

namespace fracture::app {

// Throws Error(Input) naming the body (at its scene line), the obstacle or the other
// body, and the depth (planes and rigid obstacles: the deepest node, at the obstacle's
// pose at t = 0) or the overlap volume (bodies: the exact tet-tet overlap,
// collide/overlap_volume.hpp). Touching is allowed. `obstacles`: the world's rigid
// obstacles in the order of the scene's non-plane obstacles (WorldParts::obstacles).
void requireContactFreeStart(const Scene& scene, const sim::World& world,
                             const std::vector<collide::RigidContact*>& obstacles);

}  // namespace fracture::app
