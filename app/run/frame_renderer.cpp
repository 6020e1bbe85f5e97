#include "app/run/frame_renderer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "render/png_io.hpp"
#include "sim/error.hpp"

namespace fracture::app {

std::vector<render::SurfaceMesh> toRenderMeshes(const std::vector<BodySurface>& surfaces,
                                               const BodyMaterialNames& materials) {
  std::vector<render::SurfaceMesh> out;
  for (std::size_t b = 0; b < surfaces.size(); ++b) {
    render::SurfaceMesh m;
    m.positions = surfaces[b].vertices;
    m.triangles = surfaces[b].triangles;
    m.tags.reserve(m.triangles.size());
    for (uint8_t f : surfaces[b].fracture) m.tags.push_back(f ? render::SurfaceTag::Fracture : render::SurfaceTag::Outer);
    m.material = materialSlot(materials, b, 0);
    const std::size_t count = b < materials.size() ? materials[b].size() : 0;
    if (count > 1 && surfaces[b].material.size() == m.triangles.size()) {
      m.faceMaterial.reserve(m.triangles.size());
      for (uint8_t k : surfaces[b].material)  // an index past the names: the body's own look
        m.faceMaterial.push_back(materialSlot(materials, b, k < count ? k : 0));
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<render::SurfaceMesh> frameMeshes(const std::vector<BodySurface>& surfaces,
                                             const std::vector<render::SurfaceMesh>& obstacles,
                                             const BodyMaterialNames& materials) {
  std::vector<render::SurfaceMesh> meshes = toRenderMeshes(surfaces, materials);
  meshes.insert(meshes.end(), obstacles.begin(), obstacles.end());
  return meshes;
}

std::vector<std::string> bodyNames(const Scene& scene) {
  std::vector<std::string> names;
  for (const BodySpec& b : scene.bodies) names.push_back(b.name);
  return names;
}

std::optional<float> floorHeight(const Scene& scene) {
  for (const ObstacleSpec& o : scene.obstacles)
    if (o.type == ObstacleSpec::Type::Plane && o.ground.normal.z() > 0.999)
      return static_cast<float>(o.ground.offset / o.ground.normal.z());
  return std::nullopt;
}

render::RenderSettings frameSettings(render::RenderSettings settings, const RenderSpec& spec,
                                     const std::vector<std::string>& bodies, const BodyMaterialNames& materials,
                                     std::optional<float> floor) {
  settings.bodyMaterials = materialLooks(spec, bodies, materials, settings.tagMaterials[0]);
  settings.ground.enabled = floor && spec.settings.ground.enabled;
  if (floor) settings.ground.height = *floor;
  return settings;
}

FrameRenderer::FrameRenderer(const Scene& scene, render::RenderSettings settings, const BodyMaterialNames& materials,
                             bool cameraAuto)
    : FrameRenderer(scene.name,
                    frameSettings(std::move(settings), scene.render, bodyNames(scene), materials, floorHeight(scene)),
                    materials, cameraAuto) {}

FrameRenderer::FrameRenderer(std::string sceneName, render::RenderSettings settings, BodyMaterialNames materials,
                             bool cameraAuto)
    : sceneName_(std::move(sceneName)), settings_(std::move(settings)), materials_(std::move(materials)),
      cameraAuto_(cameraAuto) {
  try {
    renderer_ = render::makeRenderer(settings_.backend);
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Input, std::string("cannot start the renderer: ") + e.what());
  }
}

void FrameRenderer::frameCamera(const std::vector<render::SurfaceMesh>& meshes) {
  frameCamera(render::computeBounds(meshes));
}

void FrameRenderer::frameCamera(render::Bounds bounds) {
  if (bounds.empty()) return;
  if (settings_.ground.enabled) {
    // Include the floor under the bodies so the landing is in view.
    bounds.extend(Eigen::Vector3f(bounds.min.x(), bounds.min.y(), settings_.ground.height));
    bounds.extend(Eigen::Vector3f(bounds.max.x(), bounds.max.y(), settings_.ground.height));
  }
  settings_.camera = render::defaultCamera(bounds, settings_.width, settings_.height, settings_.camera.verticalFovDegrees);
  settings_.camera.mode = render::CameraSettings::Mode::Manual;
  cameraFixed_ = true;
}

render::Rgb8Image FrameRenderer::renderImage(const std::vector<render::SurfaceMesh>& meshes) {
  if (cameraAuto_ && !cameraFixed_) frameCamera(meshes);
  try {
    return render::toSrgb8(renderer_->render(meshes, settings_));
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Output, std::string("rendering failed: ") + e.what());
  }
}

FrameRenderer::Seconds FrameRenderer::renderFrame(const std::vector<BodySurface>& surfaces,
                                  const std::vector<render::SurfaceMesh>& obstacles, int frame, double time,
                                  const std::string& path) {
  const auto start = std::chrono::steady_clock::now();
  const render::Rgb8Image image = renderImage(frameMeshes(surfaces, obstacles, materials_));
  const auto rendered = std::chrono::steady_clock::now();
  char t[32];
  std::snprintf(t, sizeof t, "%.6f", time);
  try {
    render::writePng(path, image, {{"Scene", sceneName_}, {"Frame", std::to_string(frame)}, {"Time", t}});
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Output, e.what());
  }
  return {std::chrono::duration<double>(rendered - start).count(),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - rendered).count()};
}

}  // namespace fracture::app
