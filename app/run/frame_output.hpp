#pragma once
// One per-frame output file of a run (frame_NNNNN.<extension>): the surfaces as PLY, the
// picture as PNG. Adding a format is one new FrameOutput class, a line in
// makeFrameOutputs and its extension in frameExtensions (app/run/frame_outputs.cpp):
// the frame loop and the stale-frame cleanup of a new or resumed run go through these.
#include <memory>
#include <string>
#include <vector>

#include "app/run/frame_surface.hpp"
#include "sim/world.hpp"

namespace fracture::app {

class FrameOutput {
public:
  virtual ~FrameOutput() = default;
  virtual const char* extension() const = 0;  // "ply", "png"
  // Writes this frame's file at `path` (atomically) and adds its stage times to world.times.
  virtual void write(sim::World& world, const std::vector<BodySurface>& surfaces, int frame,
                     const std::string& path) = 0;
};

// dir/frame_NNNNN.ext
std::string framePath(const std::string& dir, int frame, const std::string& extension);
// The frame number of a frame file name ("frame_00012.png" -> 12) when its extension
// is one of `extensions`; -1 otherwise.
int frameNumber(const std::string& fileName, const std::vector<std::string>& extensions);
// Every output's extension, whether or not this run writes it: a run replaces the
// files of any format an earlier run in the folder wrote.
const std::vector<std::string>& frameExtensions();
// Removes the frame files numbered above `last` (every one for -1) and the video; for
// -1 also the run-wide frames.pvd and frames.mtl.
void removeFramesAfter(const std::string& dir, int last);

}  // namespace fracture::app
