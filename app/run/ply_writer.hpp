#pragma once
// Binary little-endian PLY of every body's surface for one frame. Faces carry the
// body index and a fracture flag (1: crack surface, 0: original surface).
#include <string>
#include <vector>

#include "app/run/frame_surface.hpp"

namespace fracture::app {

std::string plyBytes(const std::vector<BodySurface>& surfaces);
// Written atomically.
void writePly(const std::string& path, const std::vector<BodySurface>& surfaces);

}  // namespace fracture::app
