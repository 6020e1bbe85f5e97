#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/run/atomic_file.hpp"
#include "app/run/checkpoint.hpp"
#include "app/run/run_command.hpp"
#include "app/run/frame_renderer.hpp"
#include "app/run/frame_surface.hpp"
#include "app/run/mesh_check.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/ply_writer.hpp"
#include "app/run/progress.hpp"
#include "app/run/render_overrides.hpp"
#include "app/run/run_guard.hpp"
#include "app/run/run_log.hpp"
#include "app/run/stage_profile.hpp"
#include "app/scene/scene.hpp"
#include "app/run/world_builder.hpp"
#include "sim/error.hpp"
#include "sim/fracture.hpp"
#include "sim/fragments.hpp"

namespace fracture::app {

namespace {

std::string framePath(const std::string& dir, const char* stem, int frame, const char* ext) {
  char b[64];
  std::snprintf(b, sizeof b, "%s_%05d.%s", stem, frame, ext);
  return (std::filesystem::path(dir) / b).string();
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

// Frames after `last` (and the video): a resumed run writes them again.
void removeFramesAfter(const std::string& dir, int last) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool frame = name.size() == 15 && name.rfind("frame_", 0) == 0 &&
                       (name.ends_with(".ply") || name.ends_with(".png"));
    if ((frame && std::atoi(name.c_str() + 6) > last) || name == "video.mp4") std::filesystem::remove(entry.path());
  }
}

// Temporary files of a killed run (the atomic writers' NAME.tmp<pid> and
// .NAME.tmp<pid>_<n>): never output, removed once this run holds the folder's lock.
void removeTemporaries(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 == name.size()) continue;
    if (name.find_first_not_of("0123456789_", at + 4) == std::string::npos) std::filesystem::remove(entry.path());
  }
}

std::string shellQuoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_./-=:+,@") ==
                        std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Resumed runs render as the run they continue: the checkpoint's options, unless the
// command line asks for different ones, which is refused.
void useCheckpointRendering(render::RenderSettings& s, const CheckpointRun& r, const RunOptions& o,
                            const std::string& path) {
  render::RenderSettings asked = s;
  applyRenderOverrides(asked, o.width, o.height, o.spp, o.backend);
  if ((o.width > 0 && (asked.width != r.width || asked.height != r.height)) ||
      (o.spp > 0 && asked.samplesPerPixel != r.spp) || (!o.backend.empty() && int(asked.backend) != r.backend))
    throw inputError(path + ": the frames so far were rendered at " + std::to_string(r.width) + "x" +
                     std::to_string(r.height) + ", " + std::to_string(r.spp) +
                     " samples per pixel: a resumed run renders the same way (leave out --resolution, --spp and "
                     "--backend)");
  s.width = r.width;
  s.height = r.height;
  s.samplesPerPixel = r.spp;
  s.backend = static_cast<render::Backend>(r.backend);
}

}  // namespace

int runCommand(const RunOptions& o) {
  namespace fs = std::filesystem;
  const auto wallStart = std::chrono::steady_clock::now();
  Scene scene = loadScene(o.scene);
  if (!o.resume.empty()) {
    if (!fs::exists(o.resume))
      throw inputError("--resume " + o.resume + ": no such folder (give a run's output folder)");
    const std::string dir = fs::is_directory(o.resume) ? o.resume : fs::path(o.resume).parent_path().string();
    if (!o.output.empty() && fs::weakly_canonical(o.output) != fs::weakly_canonical(dir))
      throw inputError("--resume " + o.resume + " and -o " + o.output + " name different folders: give one");
    scene.output = dir.empty() ? "." : dir;
  } else if (!o.output.empty()) {
    scene.output = o.output;
  }
  BuiltWorld built = buildWorld(scene);
  sim::World& world = built.world;
  // Taken before anything runs: a checkpoint names the scene and the state it started from.
  const CheckpointIdentity identity = identityFor(o.scene, world);
  ensureDirectory(scene.output);
  const OutputLock lock(scene.output);
  std::optional<LoadedCheckpoint> resumed;
  if (!o.resume.empty()) resumed = readCheckpoint(o.resume, identity);
  if (resumed)
    useCheckpointRendering(scene.render.settings, resumed->run, o, resumed->path);
  else
    applyRenderOverrides(scene.render.settings, o.width, o.height, o.spp, o.backend);
  const int frames = o.frames >= 0 ? o.frames : scene.frameCount();
  const int every = o.checkpointEvery > 0 ? o.checkpointEvery : resumed ? resumed->run.checkpointEvery : 0;
  const bool render = o.render && (!resumed || resumed->run.render);
  const bool ply = o.ply && (!resumed || resumed->run.ply);
  if (resumed && resumed->run.lastFrame >= frames) {
    if (!o.quiet)
      std::cerr << resumed->path << ": the checkpoint is at frame " << resumed->run.lastFrame
                << ", at or past the last frame " << frames << ": nothing to do (give --frames to go further)\n";
    return 0;
  }
  const InterruptGuard interrupt;
  world.interrupt = interrupt.flag();
  RunLog log((fs::path(scene.output) / "run.jsonl").string());
  if (resumed) {
    removeFramesAfter(scene.output, resumed->run.lastFrame);
    log.resumeFrom(resumed->run.runLog);
    log.flush();
  } else {
    removeStaleFrames(scene.output);
    fs::remove(fs::path(scene.output) / kCheckpointFile);
    fs::remove(fs::path(scene.output) / kPreviousCheckpointFile);
    log.header(scene.name, world);
  }
  removeTemporaries(scene.output);
  // Pay for use: --no-render starts no renderer at all.
  std::optional<FrameRenderer> renderer;
  if (render) renderer.emplace(scene, scene.render.settings, scene.render.cameraAuto);
  sim::FractureStage* fracture = built.parts.fracture;
  const MeshCheck meshCheck(world);
  if (resumed) {
    // The automatic camera is framed on frame 0: this world, before the restore.
    if (renderer && scene.render.cameraAuto) {
      std::vector<render::SurfaceMesh> meshes = toRenderMeshes(extractSurfaces(world));
      const std::vector<render::SurfaceMesh> obstacles = obstacleMeshes(built.parts.obstacles);
      meshes.insert(meshes.end(), obstacles.begin(), obstacles.end());
      renderer->frameCamera(meshes);
    }
    restoreWorld(*resumed, world);
    if (!o.quiet)
      std::cerr << "resuming from " << resumed->path << " at frame " << resumed->run.lastFrame << " (t = " << world.time
                << " s, step " << world.steps << ")\n";
  }

  StagePartRecorder stageParts(built.parts.tetContact);
  auto writeFrame = [&](int frame) {
    std::vector<BodySurface> surfaces;
    {
      sim::ScopedStage t(world.times, "surface");
      surfaces = extractSurfaces(world);
    }
    if (ply) {
      sim::ScopedStage t(world.times, "ply");
      writePly(framePath(scene.output, "frame", frame, "ply"), surfaces);
    }
    if (renderer) {
      const auto spent = renderer->renderFrame(surfaces, obstacleMeshes(built.parts.obstacles), frame, world.time,
                                               framePath(scene.output, "frame", frame, "png"));
      world.times.add("render", spent.render);
      world.times.add("png", spent.png);
    }
    RunLog::Extra extra;
    for (const auto& b : world.bodies) extra.fragments.push_back(sim::fragments(b.mesh));
    if (fracture) {
      const sim::FractureFrame f = fracture->takeFrame();
      extra.nodesSplit = f.statistics.nodesSplit;
      extra.pinchesSeparated = f.statistics.pinchesSeparated;
      extra.fractureChecked = true;
      stageParts.addFracture(world, f.statistics);
    }
    stageParts.addContact(world);
    if (o.checkMesh) meshCheck.check(world, frame);
    extra.state = hex(stateHash(world));
    log.frame(frame, world, extra);
    log.flush();
  };
  // Frames 0..lastFrame are on disk and in the log; the world is at a step boundary.
  auto checkpoint = [&](int lastFrame) {
    CheckpointRun c;
    c.lastFrame = lastFrame;
    c.checkpointEvery = every;
    c.width = scene.render.settings.width;
    c.height = scene.render.settings.height;
    c.spp = scene.render.settings.samplesPerPixel;
    c.backend = static_cast<int>(scene.render.settings.backend);
    c.render = render;
    c.ply = ply;
    c.runLog = log.text();
    c.stageSeconds = world.times.seconds();
    writeCheckpoint(scene.output, identity, c, world);
  };

  Progress progress(frames, frames / scene.frameRate, o.quiet);
  int written = resumed ? resumed->run.lastFrame : -1;
  try {
    if (!resumed) {
      writeFrame(0);
      written = 0;
    }
    for (int k = written + 1; k <= frames; ++k) {
      world.advanceTo(k / scene.frameRate);
      writeFrame(k);
      written = k;
      if (every > 0 && (k % every == 0 || k == frames)) {
        sim::ScopedStage t(world.times, "checkpoint");
        checkpoint(k);
      }
      progress.update(k, world.time, world.steps);
    }
  } catch (const Error& e) {
    progress.finish();
    if (e.kind() == ErrorKind::Interrupted && written >= 0) {
      // advanceTo stopped between two steps: a whole state, safe to write.
      std::string how;
      try {
        checkpoint(written);
        std::string cmd = o.program + " run " + shellQuoted(o.scene) + " --resume " + shellQuoted(scene.output);
        if (o.frames >= 0) cmd += " --frames " + std::to_string(o.frames);
        how = "; checkpoint written to " + (fs::path(scene.output) / kCheckpointFile).string() +
              ": resume with: " + cmd;
      } catch (const Error& w) {
        how = std::string("; no checkpoint could be written (") + w.what() + "): rerun to start over";
      }
      log.stop(e.what(), e.exitCode());
      log.flush();
      throw Error(ErrorKind::Interrupted, std::string(e.what()) + "; frames 0 to " + std::to_string(written) +
                                              " are in " + scene.output + how);
    }
    log.stop(e.what(), e.exitCode());
    log.flush();
    throw;
  } catch (const std::exception& e) {
    progress.finish();
    log.stop(e.what(), 70);
    log.flush();
    throw;
  }
  progress.finish();
  if (!o.quiet)
    std::cerr << "wrote frames " << (resumed ? resumed->run.lastFrame + 1 : 0) << " to " << frames << " to "
              << scene.output << " (" << world.steps << " steps of " << world.timeStep() << " s)\n";
  if (o.profile) {
    std::size_t elements = 0;
    for (const auto& b : world.bodies) elements += b.mesh.elementCount();
    printProfile(world.times, std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count(),
                 world.steps, elements, fracture ? &fracture->total() : nullptr);
  }
  if (o.video && renderer) encodeVideo(scene.output, scene.frameRate, o.quiet);
  if (o.video && !renderer) std::cerr << "fracture: --video needs rendered frames; drop --no-render\n";
  return 0;
}

}  // namespace fracture::app
