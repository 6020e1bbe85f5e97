#pragma once
// Wavefront OBJ of every body's surface for one frame: an object per body, and in it a
// group of original surface (`usemtl outer`) and one of crack surface (`usemtl fracture`),
// so Blender, meshio and assimp keep the crack faces apart. The materials are in
// frames.mtl beside the frames (written once per run).
#include <string>
#include <vector>

#include "app/run/frame_surface.hpp"

namespace fracture::app {

inline constexpr const char* kObjMaterialFile = "frames.mtl";

// `names`: one per surface (the bodies' names); characters OBJ cannot hold in a name
// (white space) become '_'.
std::string objBytes(const std::vector<BodySurface>& surfaces, const std::vector<std::string>& names);
std::string mtlBytes();

}  // namespace fracture::app
