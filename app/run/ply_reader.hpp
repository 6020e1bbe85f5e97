#pragma once
// Reads back the surface PLY files `fracture run` writes (app/run/ply_writer.hpp) into
// the same per-body surfaces, bit for bit: the numbers are the shortest text of each
// float, read with std::from_chars. A body's vertices are the contiguous run its faces
// index (the writer compacts each body to the vertices its faces use). Files from before
// the material index (runs saved before it) read with every face's material 0.
#include <string>
#include <vector>

#include "app/run/frame_surface.hpp"

namespace fracture::app {

// `bodies`: how many bodies the run had (a body without faces has no vertices either).
// Throws Error(Input) naming the file, the line and what was expected.
std::vector<BodySurface> readPly(const std::string& path, std::size_t bodies);
std::vector<BodySurface> parsePly(const std::string& text, const std::string& path, std::size_t bodies);

}  // namespace fracture::app
