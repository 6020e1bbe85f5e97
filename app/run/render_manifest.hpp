#pragma once
// The render manifest: what `fracture render` needs to draw a run's frames again
// beyond each frame's surfaces (frame_NNNNN.ply) and its line in run.jsonl (time and
// obstacle poses). `fracture run` writes it into its output folder before frame 0,
// atomically, as two files (docs/render.md describes them):
//   render.yaml    format and version, the scene's name, the bodies' names and each
//                  body's material names (in the PLY faces' material index order), the floor
//                  height, the obstacles' names, and the render section the frames
//                  were drawn with (the scene's text, with the run's --resolution,
//                  --spp and --backend written in);
//   obstacles.ply  every rigid obstacle's mesh in its own frame (the face's body index
//                  is the obstacle's index), in the frames' PLY format; none without
//                  rigid obstacles.
#include <optional>
#include <string>
#include <vector>

#include "app/scene/render_spec.hpp"
#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "collide/rigid_contact.hpp"
#include "render/surface_mesh.hpp"

namespace fracture::app {

inline constexpr const char* kRenderManifestFile = "render.yaml";
inline constexpr const char* kObstacleShapesFile = "obstacles.ply";
inline constexpr const char* kRenderManifestFormat = "fracture-render";
// Raised when a field a reader needs is added or changes meaning; a reader refuses a
// newer version than its own.
// Version 2 added the bodies' material names; a version 1 manifest still reads.
inline constexpr int kRenderManifestVersion = 2;

struct RenderManifest {
  std::string scene;                                // the scene's name (the PNGs' Scene chunk)
  std::vector<std::string> bodies;                  // in body order (PLY body index)
  std::vector<std::vector<std::string>> materials;  // per body, by PLY material index; empty: version 1
  std::optional<float> floor;                       // floor height, m; none: no floor
  std::vector<std::string> obstacles;               // in the order of run.jsonl's poses
  std::vector<render::SurfaceMesh> obstacleShapes;  // each in its own frame
  RenderSpec render;                                // as read back by loadRenderSpec
};

// `settings`: the run's render settings after its command-line overrides.
void writeRenderManifest(const std::string& dir, const Scene& scene, const render::RenderSettings& settings,
                         const BuiltWorld& built);
// Throws Error(Input) naming the folder or file and what is missing: no manifest (a
// run saved before version 1, or no run), a newer version, a damaged file.
RenderManifest readRenderManifest(const std::string& dir);

}  // namespace fracture::app
