#pragma once
// `fracture render DIR`: draws a run's frames again from what the run saved (each
// frame's surfaces, frame_NNNNN.ply; its time and obstacle poses in run.jsonl; the
// render manifest, app/run/render_manifest.hpp), without simulating. With nothing
// overridden the PNGs are the run's own, byte for byte: both go through
// FrameRenderer::renderFrame with the same meshes and settings.
#include <string>

namespace fracture::app {

struct RenderOptions {
  std::string folder;   // the run's output folder
  std::string frames;   // "A:B" (both included), "A:" (to the last so far), "N"; empty: every frame
  std::string camera;   // "auto" (frame frame 0 again) or "PX,PY,PZ,LX,LY,LZ[,FOV]"; empty: the run's
  int width = 0, height = 0, spp = 0;  // 0: the run's
  std::string backend;  // empty: the run's
  std::string scene;    // draw with this scene file's render section instead of the run's
  std::string output;   // default: the run's folder when nothing is overridden, else <folder>/render
  bool replaceFrames = false;  // let an overridden render write over the run's own PNGs
  bool quiet = false;
};

// The frames A to B of "A:B", "A:" or "N" (the last frame so far is `last`); false with
// `error` saying why when malformed or outside 0..last.
bool parseFrameRange(const std::string& text, int last, int& first, int& end, std::string& error);

// Returns the exit code; throws Error(Input) for a folder that is not a run, frames it
// does not have, a run saved without what re-rendering needs, or bad overrides.
int renderCommand(const RenderOptions& options);

}  // namespace fracture::app
