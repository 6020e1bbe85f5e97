#include <filesystem>
#include <iostream>

#include "app/atomic_file.hpp"
#include "app/commands.hpp"
#include "app/frame_surface.hpp"
#include "app/ply_writer.hpp"
#include "app/progress.hpp"
#include "app/run_log.hpp"
#include "app/scene.hpp"
#include "app/world_builder.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

std::string framePath(const std::string& dir, const char* stem, int frame, const char* ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s_%05d.%s", stem, frame, ext);
  return (std::filesystem::path(dir) / b).string();
}

}  // namespace

int runCommand(const RunOptions& o) {
  Scene scene = loadScene(o.scene);
  if (!o.output.empty()) scene.output = o.output;
  const int frames = o.frames >= 0 ? o.frames : scene.frameCount();
  sim::World world = buildWorld(scene);
  ensureDirectory(scene.output);
  RunLog log((std::filesystem::path(scene.output) / "run.jsonl").string());
  log.header(scene.name, world);

  auto writeFrame = [&](int frame) {
    if (o.ply) writePly(framePath(scene.output, "frame", frame, "ply"), extractSurfaces(world));
    log.frame(frame, world, 0.0);
    log.flush();
  };

  Progress progress(frames, frames / scene.frameRate, o.quiet);
  try {
    writeFrame(0);
    for (int k = 1; k <= frames; ++k) {
      world.advanceTo(k / scene.frameRate);
      writeFrame(k);
      progress.update(k, world.time, world.steps);
    }
  } catch (const Error& e) {
    progress.finish();
    log.stop(e.what(), e.exitCode());
    log.flush();
    throw;
  }
  progress.finish();
  if (!o.quiet)
    std::cerr << "wrote " << frames + 1 << " frames to " << scene.output << " (" << world.steps << " steps of "
              << world.timeStep() << " s)\n";
  return 0;
}

}  // namespace fracture::app
