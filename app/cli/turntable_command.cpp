#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/run/atomic_file.hpp"
#include "app/cli/commands.hpp"
#include "app/scene/scalar_number.hpp"
#include "app/run/frame_renderer.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/progress.hpp"
#include "app/run/render_overrides.hpp"
#include "app/run/world_builder.hpp"
#include "render/contact_sheet.hpp"
#include "render/png_io.hpp"
#include "sim/error.hpp"

namespace fracture::app {

int turntableCommand(const TurntableOptions& o) {
  Scene scene = loadScene(o.scene);
  // The scene's duration bounds its steps (kMaxSteps); a later time is not its run.
  if (!(o.time <= scene.duration))
    throw inputError("--time " + shortNumber(o.time) + " is past the duration of " + o.scene + ", " +
                     shortNumber(scene.duration) + " s: give at most that (or raise duration in the scene)");
  if (!o.output.empty()) scene.output = o.output;
  applyRenderOverrides(scene.render.settings, o.width, o.height, o.spp, o.backend);
  BuiltWorld built = buildWorld(scene);
  sim::World& world = built.world;
  if (o.time > 0) {
    if (!o.quiet) std::cerr << "simulating to t = " << shortNumber(o.time) << " s\n";
    // Frame by frame, as `fracture run` advances, with its progress lines.
    const int frames = static_cast<int>(std::ceil(o.time * scene.frameRate - 1e-9));
    Progress progress(frames, o.time, o.quiet);
    for (int k = 1; k <= frames; ++k) {
      world.advanceTo(std::min(k / scene.frameRate, o.time));
      progress.update(k, world.time, world.steps);
    }
    progress.finish();
  }
  ensureDirectory(scene.output);
  FrameRenderer renderer(scene, scene.render.settings, materialNames(world), false);
  const auto meshes =
      frameMeshes(extractSurfaces(world), obstacleMeshes(built.parts.obstacles), materialNames(world));
  render::Bounds bounds = render::computeBounds(meshes);
  const render::RenderSettings& base = renderer.settings();
  if (base.ground.enabled) bounds.extend(Eigen::Vector3f(bounds.center().x(), bounds.center().y(), base.ground.height));
  std::vector<render::Rgb8Image> views;
  std::vector<std::string> labels;
  for (int i = 0; i < o.views; ++i) {
    render::RenderSettings s = base;
    s.camera = render::orbitCamera(bounds, i, o.views, s.width, s.height, s.camera.verticalFovDegrees);
    s.camera.mode = render::CameraSettings::Mode::Manual;
    FrameRenderer view(scene, s, materialNames(world), false);
    views.push_back(view.renderImage(meshes));
    char name[64];
    std::snprintf(name, sizeof name, "turntable_%03d.png", i);
    const std::string path = (std::filesystem::path(scene.output) / name).string();
    try {
      render::writePng(path, views.back(), {{"Scene", scene.name}, {"View", std::to_string(i)}});
    } catch (const std::exception& e) {
      throw Error(ErrorKind::Output, e.what());
    }
    char label[32];
    std::snprintf(label, sizeof label, "%.0f deg", 360.0 * i / o.views);
    labels.push_back(label);
    if (!o.quiet) std::cerr << "wrote " << path << "\n";
  }
  const std::string sheet = (std::filesystem::path(scene.output) / "turntable_sheet.png").string();
  try {
    render::writePng(sheet, render::composeContactSheet(views, labels), {{"Scene", scene.name}});
  } catch (const std::exception& e) {
    throw Error(ErrorKind::Output, e.what());
  }
  if (!o.quiet) std::cerr << "wrote " << sheet << "\n";
  return 0;
}

}  // namespace fracture::app
