#pragma once
// ASCII PLY of every body's surface for one frame. Faces carry the body index, a
// fracture flag (1: crack surface, 0: original surface) and the material index of the
// element under the face (0 in a body of one material; the render manifest names them).
//
// Why ASCII: meshio's binary PLY reader (5.0, Debian 12) reads no scalar face property
// after the index list (a TypeError, or an IndexError once crack faces exist), so the
// labels could only be kept in binary by moving them to the vertices, which would mean
// giving crack faces their own vertex copies and breaking the shared seams that keep each
// fragment one closed surface. meshio, VTK, Blender and assimp all read ASCII PLY, and
// meshio keeps `body`, `fracture` and `material` as cell data (tests/end_to_end/outside_readers_test.cpp).
// Coordinates are written as the shortest text that reads back to the same float.
#include <string>
#include <vector>

#include "app/run/frame_surface.hpp"

namespace fracture::app {

std::string plyBytes(const std::vector<BodySurface>& surfaces);
// Written atomically.
void writePly(const std::string& path, const std::vector<BodySurface>& surfaces);

}  // namespace fracture::app
