#pragma once
// Which files a run writes per frame: the scene's `outputs: [png, ply, vtu, obj]` or
// the command line's `--outputs png,vtu` (the command line wins). PNG and PLY by default.
#include <optional>
#include <string>
#include <vector>

namespace fracture::app {

struct OutputSpec {
  bool png = true;   // rendered picture (app/run/frame_renderer.hpp)
  bool ply = true;   // surfaces with body and fracture labels (app/run/ply_writer.hpp)
  bool vtu = false;  // tetrahedral mesh with stress and velocity fields, plus frames.pvd (app/run/vtu_writer.hpp)
  bool obj = false;  // surfaces with usemtl outer / fracture groups, plus frames.mtl (app/run/obj_writer.hpp)
};

// "png, ply, vtu, obj"
std::string outputFormatNames();
// The formats named in `words` (each once at most, at least one); an error message
// naming the word that is not a format, or nothing.
std::optional<std::string> parseOutputFormats(const std::vector<std::string>& words, OutputSpec& out);

}  // namespace fracture::app
