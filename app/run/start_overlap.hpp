#pragma once
// Bodies that start inside a plane obstacle or inside each other, refused before the
// first step. The penalty forces of such a start are not a collision the step can
// resolve: a slab 1.4 mm into the floor gained about 3 kJ, and the stability monitor
// then advised a smaller step, which never helps.
#include "app/scene/scene.hpp"
#include "sim/world.hpp"

namespace fracture::app {

// Throws Error(Input) naming the body (at its scene line), the plane or the other body,
// and the depth (planes: the deepest node) or the overlap volume (bodies: the exact
// tet-tet overlap, collide/overlap_volume.hpp). Touching is allowed.
void requireContactFreeStart(const Scene& scene, const sim::World& world);

}  // namespace fracture::app
