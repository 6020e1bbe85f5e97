#pragma once
// The inside tests of a body's mesh regions (`regions:` whose shape is `type: mesh`, a
// closed .stl or .obj surface): each file read at its scale, checked closed,
// consistently oriented and outward (the rules mesh obstacles follow,
// surface_file.hpp), and made a sim::SurfaceInside in the shape's own frame. Done when
// the world is built, not when the scene is parsed (scene/ reads no mesh files; rooms,
// docs/design.md), so `fracture check` reports a bad surface too.
#include <memory>
#include <vector>

#include "app/scene/scene.hpp"
#include "sim/surface_inside.hpp"

namespace fracture::app {

// One entry per region of `body`, null for a box, sphere or cylinder; empty when the body
// has no mesh region. A surface that cannot be read, is open (an edge of one triangle),
// or is inside out throws Error(Input) naming the scene file, line and the region's
// shape.path key, then the surface file's own complaint (the first bad edge).
std::vector<std::shared_ptr<const sim::SurfaceInside>> regionSurfaces(const BodySpec& body);

}  // namespace fracture::app
