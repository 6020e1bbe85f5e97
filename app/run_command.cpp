#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/atomic_file.hpp"
#include "app/commands.hpp"
#include "app/frame_renderer.hpp"
#include "app/frame_surface.hpp"
#include "app/obstacle_surface.hpp"
#include "app/ply_writer.hpp"
#include "app/progress.hpp"
#include "app/render_overrides.hpp"
#include "app/run_guard.hpp"
#include "app/run_log.hpp"
#include "app/scene.hpp"
#include "app/world_builder.hpp"
#include "sim/error.hpp"
#include "sim/fracture.hpp"
#include "sim/fragments.hpp"
#include "sim/mesh_invariants.hpp"

namespace fracture::app {

namespace {

std::string framePath(const std::string& dir, const char* stem, int frame, const char* ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s_%05d.%s", stem, frame, ext);
  return (std::filesystem::path(dir) / b).string();
}

sim::FractureStage* fractureStage(sim::World& w) {
  for (auto& s : w.postStepStages)
    if (auto* f = dynamic_cast<sim::FractureStage*>(s.get())) return f;
  return nullptr;
}

void encodeVideo(const std::string& dir, double frameRate, bool quiet) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) {
    std::cerr << "fracture: --video: ffmpeg is not installed (apt-get install ffmpeg); the PNG frames are in " << dir
              << "\n";
    return;
  }
  const std::string out = (std::filesystem::path(dir) / "video.mp4").string();
  const std::string cmd = "ffmpeg -y -loglevel error -framerate " + std::to_string(frameRate) + " -i '" + dir +
                          "/frame_%05d.png' -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' '" +
                          out + "'";
  if (std::system(cmd.c_str()) != 0) throw Error(ErrorKind::Output, out + ": ffmpeg failed to encode the frames");
  if (!quiet) std::cerr << "wrote " << out << "\n";
}

// A new run replaces the last one in its folder: stale frames past this run's end
// would otherwise be mistaken for its own.
void removeStaleFrames(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.size() == 15 && name.rfind("frame_", 0) == 0 &&
                       (name.ends_with(".ply") || name.ends_with(".png"));
    if (frame || name == "video.mp4") std::filesystem::remove(entry.path());
  }
}

void printProfile(const sim::StageTimes& times, double wall, long long steps, std::size_t elements) {
  std::fprintf(stderr, "\n%-20s %10s %8s %12s\n", "stage", "seconds", "share", "us/step");
  double sum = 0;
  for (const auto& [name, s] : times.seconds()) sum += s;
  for (const auto& [name, s] : times.seconds())
    std::fprintf(stderr, "%-20s %10.3f %7.1f%% %12.2f\n", name.c_str(), s, 100 * s / wall,
                 steps ? 1e6 * s / steps : 0.0);
  std::fprintf(stderr, "%-20s %10.3f %7.1f%%\n", "other", wall - sum, 100 * (wall - sum) / wall);
  std::fprintf(stderr, "%-20s %10.3f   (%lld steps, %.3g element-steps/s in the force pass)\n", "total", wall, steps,
               times.seconds().count("forces") ? double(elements) * steps / times.seconds().at("forces") : 0.0);
}

}  // namespace

int runCommand(const RunOptions& o) {
  const auto wallStart = std::chrono::steady_clock::now();
  Scene scene = loadScene(o.scene);
  if (!o.output.empty()) scene.output = o.output;
  applyRenderOverrides(scene.render.settings, o.width, o.height, o.spp, o.backend);
  const int frames = o.frames >= 0 ? o.frames : scene.frameCount();
  sim::World world = buildWorld(scene);
  ensureDirectory(scene.output);
  const OutputLock lock(scene.output);
  const InterruptGuard interrupt;
  world.interrupt = interrupt.flag();
  removeStaleFrames(scene.output);
  RunLog log((std::filesystem::path(scene.output) / "run.jsonl").string());
  log.header(scene.name, world);
  // Pay for use: --no-render starts no renderer at all.
  std::optional<FrameRenderer> renderer;
  if (o.render) renderer.emplace(scene, scene.render.settings, scene.render.cameraAuto);
  sim::FractureStage* fracture = fractureStage(world);
  std::vector<sim::MeshReference> reference;
  for (const auto& b : world.bodies) reference.push_back(sim::referenceOf(b.mesh, b.material.density));

  auto writeFrame = [&](int frame) {
    std::vector<BodySurface> surfaces;
    {
      sim::ScopedStage t(world.times, "surface");
      surfaces = extractSurfaces(world);
    }
    if (o.ply) {
      sim::ScopedStage t(world.times, "ply");
      writePly(framePath(scene.output, "frame", frame, "ply"), surfaces);
    }
    if (renderer)
      world.times.add("render", renderer->renderFrame(surfaces, obstacleMeshes(world), frame, world.time,
                                                      framePath(scene.output, "frame", frame, "png")));
    RunLog::Extra extra;
    for (const auto& b : world.bodies) extra.fragments.push_back(sim::fragments(b.mesh));
    if (fracture) {
      const sim::FractureFrame f = fracture->takeFrame();
      extra.nodesSplit = f.statistics.nodesSplit;
      extra.fractureChecked = true;
    }
    if (o.checkMesh) {
      for (std::size_t b = 0; b < world.bodies.size(); ++b) {
        const auto bad = sim::checkMeshInvariants(world.bodies[b].mesh, reference[b]);
        if (!bad.empty())
          throw std::runtime_error("mesh invariant broken in body '" + world.bodies[b].name + "' at frame " +
                                   std::to_string(frame) + ": " + bad.front());
      }
    }
    log.frame(frame, world, extra);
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
    if (e.kind() == ErrorKind::Interrupted)
      throw Error(ErrorKind::Interrupted, std::string(e.what()) + "; frames 0 to " +
                                              std::to_string(int(world.time * scene.frameRate)) + " are in " +
                                              scene.output + " (resuming is not there yet: rerun to start over)");
    throw;
  } catch (const std::exception& e) {
    progress.finish();
    log.stop(e.what(), 70);
    log.flush();
    throw;
  }
  progress.finish();
  if (!o.quiet)
    std::cerr << "wrote " << frames + 1 << " frames to " << scene.output << " (" << world.steps << " steps of "
              << world.timeStep() << " s)\n";
  if (o.profile) {
    std::size_t elements = 0;
    for (const auto& b : world.bodies) elements += b.mesh.elementCount();
    printProfile(world.times, std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count(),
                 world.steps, elements);
  }
  if (o.video && renderer) encodeVideo(scene.output, scene.frameRate, o.quiet);
  if (o.video && !renderer) std::cerr << "fracture: --video needs rendered frames; drop --no-render\n";
  return 0;
}

}  // namespace fracture::app
