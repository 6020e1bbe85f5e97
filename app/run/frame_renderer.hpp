#pragma once
// Renders the world's surfaces to PNG frames in the run's process: one renderer made
// once and reused, the camera fixed from the first frame (so the view does not chase
// flying debris), the ground drawn where the scene's ground plane is.
#include <memory>
#include <optional>
#include <string>

#include "app/run/frame_surface.hpp"
#include "app/run/material_looks.hpp"
#include "app/scene/scene.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"

namespace fracture::app {

// The run's surfaces as the renderer's meshes: crack faces tagged Fracture, each body's
// faces in the look slot of their element's material (app/run/material_looks.hpp; all
// in the body's first slot when `materials` does not name several for it).
std::vector<render::SurfaceMesh> toRenderMeshes(const std::vector<BodySurface>& surfaces,
                                               const BodyMaterialNames& materials = {});

// A frame's meshes in drawing order: the bodies' surfaces, then the obstacles.
std::vector<render::SurfaceMesh> frameMeshes(const std::vector<BodySurface>& surfaces,
                                             const std::vector<render::SurfaceMesh>& obstacles,
                                             const BodyMaterialNames& materials = {});

// What the frames' look takes from the scene beyond its render section: the bodies'
// names (their materials) and the height of the floor (the first upward ground plane;
// none, no floor). `fracture render` reads these from the run's render manifest.
std::vector<std::string> bodyNames(const Scene& scene);
std::optional<float> floorHeight(const Scene& scene);
// The settings every frame is drawn with: `settings` (the render section's, with any
// command-line overrides) given the looks of each body's materials (`materials`, by
// name; material_looks.hpp) and the floor at `floor` when `spec` shows the ground.
render::RenderSettings frameSettings(render::RenderSettings settings, const RenderSpec& spec,
                                     const std::vector<std::string>& bodies, const BodyMaterialNames& materials,
                                     std::optional<float> floor);

class FrameRenderer {
public:
  // `materials`: the built world's (materialNames(world)).
  FrameRenderer(const Scene& scene, render::RenderSettings settings, const BodyMaterialNames& materials,
                bool cameraAuto);
  // `settings` as frameSettings() made them for the same `materials`.
  FrameRenderer(std::string sceneName, render::RenderSettings settings, BodyMaterialNames materials, bool cameraAuto);
  // Renders and writes `path` atomically with scene, frame and time in text chunks.
  // Returns the seconds spent rendering (with the surface conversion) and writing the PNG.
  // `obstacles` are drawn as they are (tagged Obstacle).
  struct Seconds {
    double render = 0, png = 0;
  };
  Seconds renderFrame(const std::vector<BodySurface>& surfaces, const std::vector<render::SurfaceMesh>& obstacles,
                     int frame, double time, const std::string& path);
  render::Rgb8Image renderImage(const std::vector<render::SurfaceMesh>& meshes);
  const render::RenderSettings& settings() const { return settings_; }
  // Frames the camera on these meshes (and the ground beneath them).
  void frameCamera(const std::vector<render::SurfaceMesh>& meshes);
  // Frames it on these bounds (and the ground beneath them): `fracture render --camera
  // whole_run` gives the union of every frame's.
  void frameCamera(render::Bounds bounds);

private:
  std::string sceneName_;
  render::RenderSettings settings_;
  BodyMaterialNames materials_;
  bool cameraAuto_, cameraFixed_ = false;
  std::unique_ptr<render::Renderer> renderer_;
};

}  // namespace fracture::app
