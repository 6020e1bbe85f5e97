#include "app/run/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "app/run/atomic_file.hpp"
#include "app/run/checkpoint.hpp"
#include "app/run/frame_output.hpp"
#include "app/run/frame_outputs.hpp"
#include "app/run/output_folder.hpp"
#include "app/run/frame_renderer.hpp"
#include "app/run/frame_surface.hpp"
#include "app/run/mesh_check.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/progress.hpp"
#include "app/run/render_manifest.hpp"
#include "app/run/render_overrides.hpp"
#include "app/run/run_guard.hpp"
#include "app/run/run_log.hpp"
#include "app/run/stage_profile.hpp"
#include "app/run/subprocess.hpp"
#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "sim/error.hpp"
#include "sim/fracture.hpp"
#include "sim/fragments.hpp"

namespace fracture::app {

namespace {

// The frames as an H.264 video at `videoRate` frames per second of video (ffmpeg run
// from an argument list: any path works, none can inject a command). A simulation at
// more frames per second than that plays in slow motion; the factor is printed.
void encodeVideo(const std::string& dir, double frameRate, double videoRate, bool quiet) {
  if (!findProgram("ffmpeg")) {
    std::cerr << "fracture: --video: ffmpeg is not installed (apt-get install ffmpeg); the PNG frames are in " << dir
              << "\n";
    return;
  }
  const std::string out = (std::filesystem::path(dir) / "video.mp4").string();
  // ffmpeg reads `%` in an image-sequence pattern as a format: a folder name holding
  // one is escaped as `%%`.
  std::string pattern;
  for (char c : (std::filesystem::path(dir) / "frame_").string()) pattern += c == '%' ? std::string("%%") : std::string(1, c);
  pattern += "%05d.png";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.9g", videoRate);
  const ProgramResult r = runProgram({"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", rate, "-i", pattern,
                                      "-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
                                      "-f", "mp4", out},
                                     true);
  if (r.exitCode != 0)
    throw Error(ErrorKind::Output, out + ": ffmpeg failed to encode the frames" +
                                       (r.output.empty() ? std::string() : ": " + r.output.substr(0, 400)));
  if (!quiet) {
    std::cerr << "wrote " << out << " at " << videoRate << " frames/s";
    if (frameRate > videoRate * 1.0000001) std::cerr << " (slow motion: " << frameRate / videoRate << "x)";
    std::cerr << "\n";
  }
}

// Temporary files of a killed run (the atomic writers' NAME.tmp<pid> and
// .NAME.tmp<pid>_<n>, files): never output, removed once this run holds the folder's
// lock. Anything else so named is not the writers' and stays.
void removeTemporaries(const std::string& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const std::size_t at = name.rfind(".tmp");
    if (at == std::string::npos || at + 4 == name.size()) continue;
    std::error_code ec;
    if (name.find_first_not_of("0123456789_", at + 4) == std::string::npos && entry.is_regular_file(ec))
      removeRunFile(entry.path());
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

// The output folder: a resumed run's own, else -o, else the scene's.
void chooseOutput(Scene& scene, const RunOptions& o) {
  namespace fs = std::filesystem;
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
}

// What this run does: from the options, or for a resumed run from its checkpoint.
struct RunPlan {
  int frames = 0;  // last frame
  int every = 0;   // checkpoint every this many frames (0: only on interrupt)
  bool render = true, ply = true, vtu = false, obj = false;
};

RunPlan planOf(const Scene& scene, const RunOptions& o, const std::optional<LoadedCheckpoint>& resumed) {
  RunPlan p;
  p.frames = o.frames >= 0 ? o.frames : scene.frameCount();
  p.every = o.checkpointEvery > 0 ? o.checkpointEvery : resumed ? resumed->run.checkpointEvery : 0;
  OutputSpec formats = scene.outputs;
  if (!o.outputs.empty())
    if (const auto e = parseOutputFormats(o.outputs, formats)) throw inputError("--outputs: " + *e);
  if (resumed) {  // a resumed run writes what the run it continues wrote
    const CheckpointRun& r = resumed->run;
    formats = {r.render, r.ply, r.vtu, r.obj};
  }
  p.render = o.render && formats.png;
  p.ply = o.ply && formats.ply;
  p.vtu = formats.vtu;
  p.obj = formats.obj;
  return p;
}

// One frame's files and its line in the log, in a fixed order: surfaces, each output
// (PLY, VTU, OBJ, PNG), fragments, obstacle poses and stage parts, the mesh check, the
// state hash, the log line.
class FrameWriter {
public:
  FrameWriter(const Scene& scene, const RunPlan& plan, const MeshCheck* meshCheck, BuiltWorld& built, RunLog& log,
              FrameRenderer* renderer)
      : dir_(scene.output), world_(built.world), fracture_(built.parts.fracture), log_(log),
        stageParts_(built.parts.tetContact), meshCheck_(meshCheck), obstacles_(built.parts.obstacles),
        outputs_(makeFrameOutputs({plan.render, plan.ply, plan.vtu, plan.obj}, scene.frameRate, renderer,
                                  built.parts.obstacles)) {}
  void operator()(int frame) {
    std::vector<BodySurface> surfaces;
    {
      sim::ScopedStage t(world_.times, "surface");
      surfaces = extractSurfaces(world_);
    }
    for (auto& out : outputs_) out->write(world_, surfaces, frame, framePath(dir_, frame, out->extension()));
    RunLog::Extra extra;
    for (const auto& b : world_.bodies) extra.fragments.push_back(sim::fragments(b.mesh));
    for (const collide::RigidContact* o : obstacles_)
      extra.obstacles.push_back({std::string(o->name()), o->pose().position, o->pose().orientation});
    if (fracture_) {
      const sim::FractureFrame f = fracture_->takeFrame();
      extra.nodesSplit = f.statistics.nodesSplit;
      extra.pinchesSeparated = f.statistics.pinchesSeparated;
      extra.fractureChecked = true;
      stageParts_.addFracture(world_, f.statistics);
    }
    stageParts_.addContact(world_);
    if (meshCheck_) meshCheck_->check(world_, frame);
    extra.state = hex(stateHash(world_));
    log_.frame(frame, world_, extra);
    log_.flush();
  }

private:
  std::string dir_;
  sim::World& world_;
  sim::FractureStage* fracture_;
  RunLog& log_;
  StagePartRecorder stageParts_;
  const MeshCheck* meshCheck_;  // null: no --check-mesh
  std::vector<collide::RigidContact*> obstacles_;
  std::vector<std::unique_ptr<FrameOutput>> outputs_;
};

// Frames 0..lastFrame are on disk and in the log; the world is at a step boundary.
void writeCheckpointAt(int lastFrame, const Scene& scene, const RunPlan& plan, const CheckpointIdentity& identity,
                       const RunLog& log, const sim::World& world) {
  CheckpointRun c;
  c.lastFrame = lastFrame;
  c.checkpointEvery = plan.every;
  c.width = scene.render.settings.width;
  c.height = scene.render.settings.height;
  c.spp = scene.render.settings.samplesPerPixel;
  c.backend = static_cast<int>(scene.render.settings.backend);
  c.render = plan.render;
  c.ply = plan.ply;
  c.vtu = plan.vtu;
  c.obj = plan.obj;
  c.runLog = log.text();
  c.stageSeconds = world.times.seconds();
  writeCheckpoint(scene.output, identity, c, world);
}

// An interrupt between two steps leaves a whole state: checkpoint it and say how to go on.
Error interrupted(const Error& e, int written, const Scene& scene, const RunOptions& o,
                  const std::function<void(int)>& checkpoint) {
  std::string how;
  try {
    checkpoint(written);
    std::string cmd = o.program + " run " + shellQuoted(o.scene) + " --resume " + shellQuoted(scene.output);
    if (o.frames >= 0) cmd += " --frames " + std::to_string(o.frames);
    how = "; checkpoint written to " + (std::filesystem::path(scene.output) / kCheckpointFile).string() +
          ": resume with: " + cmd;
  } catch (const Error& w) {
    how = std::string("; no checkpoint could be written (") + w.what() + "): rerun to start over";
  }
  return Error(ErrorKind::Interrupted,
               std::string(e.what()) + "; frames 0 to " + std::to_string(written) + " are in " + scene.output + how);
}

// A new run replaces the last one in its folder (stale frames past its end would be
// mistaken for its own); a resumed one goes on from its checkpoint's log. Either saves
// what `fracture render` needs beside the frames (app/run/render_manifest.hpp).
void prepareFolder(const Scene& scene, const std::optional<LoadedCheckpoint>& resumed, RunLog& log,
                   const BuiltWorld& built) {
  const sim::World& world = built.world;
  namespace fs = std::filesystem;
  if (resumed) {
    removeFramesAfter(scene.output, resumed->run.lastFrame);
    log.resumeFrom(resumed->run.runLog);
    log.flush();
  } else {
    removeFramesAfter(scene.output, -1);
    removeRunFile(fs::path(scene.output) / kCheckpointFile);
    removeRunFile(fs::path(scene.output) / kPreviousCheckpointFile);
    log.header(scene.name, world);
    log.flush();  // before any frame: the mark that a run wrote this folder (app/run/output_folder.hpp)
  }
  removeTemporaries(scene.output);
  writeRenderManifest(scene.output, scene, scene.render.settings, built);
}

// What this process did, for --profile: a resumed run's table covers its own steps and
// seconds only, against its own wall time.
struct ThisRun {
  std::chrono::steady_clock::time_point wallStart;
  sim::StageTimes timesBefore;
  long long stepsBefore = 0;
};

// Restores a checkpoint into the world; the automatic camera is framed on frame 0 first.
void resume(const LoadedCheckpoint& resumed, const Scene& scene, BuiltWorld& built, FrameRenderer* renderer,
            bool quiet, ThisRun& thisRun) {
  sim::World& world = built.world;
  if (renderer && scene.render.cameraAuto) {
    renderer->frameCamera(frameMeshes(extractSurfaces(world), obstacleMeshes(built.parts.obstacles)));
  }
  restoreWorld(resumed, world);
  thisRun.timesBefore = world.times;
  thisRun.stepsBefore = world.steps;
  if (!quiet)
    std::cerr << "resuming from " << resumed.path << " at frame " << resumed.run.lastFrame << " (t = " << world.time
              << " s, step " << world.steps << ")\n";
}

void report(const RunOptions& o, const Scene& scene, const BuiltWorld& built, int firstFrame, int lastFrame,
            const ThisRun& thisRun) {
  const sim::World& world = built.world;
  if (!o.quiet)
    std::cerr << "wrote frames " << firstFrame << " to " << lastFrame << " to " << scene.output << " ("
              << world.steps << " steps of " << world.timeStep() << " s)\n";
  if (!o.quiet && world.massScalingTarget() > 0)
    std::cerr << "mass scaling added " << world.addedMass() << " kg (" << 100 * world.addedMassFraction()
              << "% of the bodies' mass) to keep the step above " << world.massScalingTarget() << " s\n";
  if (o.profile) {
    std::size_t elements = 0;
    for (const auto& b : world.bodies) elements += b.mesh.elementCount();
    const sim::FractureStage* fracture = built.parts.fracture;
    if (firstFrame > 0)
      std::cerr << "\nprofile of this run only (frames " << firstFrame << " to " << lastFrame
                << "); run.jsonl's stage_seconds hold the whole run's\n";
    printProfile(stageTimesSince(world.times, thisRun.timesBefore),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - thisRun.wallStart).count(),
                 world.steps - thisRun.stepsBefore, elements, fracture ? &fracture->total() : nullptr,
                 built.parts.tetContact ? &built.parts.tetContact->statistics() : nullptr);
  }
}

// --video: the frames as video.mp4, when the run rendered them.
void videoOf(const Scene& scene, const RunOptions& o, bool rendered) {
  if (rendered)
    encodeVideo(scene.output, scene.frameRate, o.videoFps, o.quiet);
  else
    std::cerr << "fracture: --video needs rendered frames: drop --no-render, and keep png in the outputs\n";
}

}  // namespace

int runCommand(const RunOptions& o) {
  namespace fs = std::filesystem;
  ThisRun thisRun{std::chrono::steady_clock::now()};
  Scene scene = loadScene(o.scene);
  chooseOutput(scene, o);
  BuiltWorld built = buildWorld(scene);
  sim::World& world = built.world;
  // Taken before anything runs: a checkpoint names the scene and the state it started from.
  const CheckpointIdentity identity = identityFor(o.scene, world);
  ensureDirectory(scene.output);
  const OutputLock lock(scene.output);
  checkOutputFolder(scene.output, !o.resume.empty());
  std::optional<LoadedCheckpoint> resumed;
  if (!o.resume.empty()) resumed = readCheckpoint(o.resume, identity);
  if (resumed)
    useCheckpointRendering(scene.render.settings, resumed->run, o, resumed->path);
  else
    applyRenderOverrides(scene.render.settings, o.width, o.height, o.spp, o.backend);
  const RunPlan plan = planOf(scene, o, resumed);
  if (resumed && resumed->run.lastFrame >= plan.frames) {
    if (!o.quiet)
      std::cerr << resumed->path << ": the checkpoint is at frame " << resumed->run.lastFrame
                << ", at or past the last frame " << plan.frames << ": nothing to do (give --frames to go further)\n";
    return 0;
  }
  const InterruptGuard interrupt;
  world.interrupt = interrupt.flag();
  RunLog log((fs::path(scene.output) / kRunLogFile).string());
  prepareFolder(scene, resumed, log, built);
  // Pay for use: --no-render starts no renderer at all.
  std::optional<FrameRenderer> renderer;
  if (plan.render) renderer.emplace(scene, scene.render.settings, materialNames(world), scene.render.cameraAuto);
  FrameRenderer* pictures = renderer ? &*renderer : nullptr;
  const MeshCheck meshCheck(world);  // the meshes as built, before a resume's restore
  if (resumed) resume(*resumed, scene, built, pictures, o.quiet, thisRun);
  FrameWriter writeFrame(scene, plan, o.checkMesh ? &meshCheck : nullptr, built, log, pictures);
  const auto checkpoint = [&](int last) { writeCheckpointAt(last, scene, plan, identity, log, world); };
  Progress progress(plan.frames, plan.frames / scene.frameRate, o.quiet);
  int written = resumed ? resumed->run.lastFrame : -1;
  bool warnedMass = false;
  try {
    if (!resumed) {
      writeFrame(0);
      written = 0;
    }
    for (int k = written + 1; k <= plan.frames; ++k) {
      world.advanceTo(k / scene.frameRate);
      if (!world.massScalingWarning.empty() && !warnedMass) {
        if (!o.quiet) std::cerr << "warning: " << world.massScalingWarning << "\n";
        warnedMass = true;
      }
      writeFrame(k);
      written = k;
      if (plan.every > 0 && (k % plan.every == 0 || k == plan.frames)) {
        sim::ScopedStage t(world.times, "checkpoint");
        checkpoint(k);
      }
      progress.update(k, world.time, world.steps);
    }
  } catch (const Error& e) {
    progress.finish();
    const bool resumable = e.kind() == ErrorKind::Interrupted && written >= 0;
    const std::optional<Error> stop =
        resumable ? std::optional<Error>(interrupted(e, written, scene, o, checkpoint)) : std::nullopt;
    log.stop(e.what(), e.exitCode());
    log.flush();
    if (stop) throw *stop;
    throw;
  } catch (const std::exception& e) {
    progress.finish();
    log.stop(e.what(), 70);
    log.flush();
    throw;
  }
  progress.finish();
  report(o, scene, built, resumed ? resumed->run.lastFrame + 1 : 0, plan.frames, thisRun);
  if (o.video) videoOf(scene, o, renderer.has_value());
  return 0;
}

}  // namespace fracture::app
