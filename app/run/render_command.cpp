#include "app/run/render_command.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "app/run/atomic_file.hpp"
#include "app/run/frame_output.hpp"
#include "app/run/frame_renderer.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/output_folder.hpp"
#include "app/run/ply_reader.hpp"
#include "app/run/progress.hpp"
#include "app/run/render_manifest.hpp"
#include "app/run/render_overrides.hpp"
#include "app/run/run_log_reader.hpp"
#include "app/scene/scene.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

namespace fs = std::filesystem;

// The mark `fracture render` leaves in a folder it draws into (other than the run's):
// frame files beside it are its own, so a later render may replace them.
constexpr const char* kRenderMarkFile = "rendered_from.txt";

bool parseInt(std::string_view s, int& v) {
  return !s.empty() && std::from_chars(s.data(), s.data() + s.size(), v).ptr == s.data() + s.size();
}

// Comma-separated finite numbers; false if any is not one.
bool parseNumbers(const std::string& text, std::vector<float>& out) {
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    float x = 0;
    if (comma == at || std::from_chars(text.data() + at, text.data() + comma, x).ptr != text.data() + comma ||
        !std::isfinite(x))
      return false;
    out.push_back(x);
    at = comma + 1;
  }
  return true;
}

constexpr const char* kWholeRun = "whole_run";

// --camera: "auto" frames frame 0 again (at the new size), "whole_run" every frame at
// once; six or seven numbers place the camera at a position looking at a point, with a
// vertical field of view in degrees.
void applyCamera(const std::string& text, render::RenderSettings& s, bool& cameraAuto) {
  if (text.empty()) return;
  if (text == "auto" || text == kWholeRun) {
    cameraAuto = true;
    s.camera.mode = render::CameraSettings::Mode::Auto;
    return;
  }
  std::vector<float> v;
  if (!parseNumbers(text, v) || (v.size() != 6 && v.size() != 7))
    throw inputError("--camera must be auto, whole_run or PX,PY,PZ,LX,LY,LZ[,FOV_DEG] (position and look-at point in m, field "
                     "of view in degrees), got '" + text + "'");
  s.camera.position = Eigen::Vector3f(v[0], v[1], v[2]);
  s.camera.lookAt = Eigen::Vector3f(v[3], v[4], v[5]);
  if (v.size() == 7) s.camera.verticalFovDegrees = v[6];
  const Eigen::Vector3f view = s.camera.lookAt - s.camera.position;
  if (view.norm() == 0) throw inputError("--camera: the look-at point must differ from the position, got '" + text + "'");
  if (view.normalized().cross(s.camera.up.normalized()).norm() < 1e-4f)
    throw inputError("--camera: the view must not be straight up or down (z is up), got '" + text + "'");
  if (!(s.camera.verticalFovDegrees > 0 && s.camera.verticalFovDegrees < 170))
    throw inputError("--camera: the field of view must be between 0 and 170 degrees, got '" + text + "'");
  s.camera.mode = render::CameraSettings::Mode::Manual;
  cameraAuto = false;
}

// The render section to draw with: the run's, or --scene's (its bodies' materials by
// the run's body names).
RenderSpec renderSpecOf(const RenderOptions& o, const RenderManifest& m) {
  if (o.scene.empty()) return m.render;
  const Scene scene = loadScene(o.scene);
  for (const auto& [name, material] : scene.render.bodyMaterials)
    if (std::find(m.bodies.begin(), m.bodies.end(), name) == m.bodies.end())
      throw inputError(o.scene + ": render.bodies." + name + " names no body of the run in " + o.folder);
  return scene.render;
}

// Where the pictures go, checked: the run's folder only when they are its own frames
// (nothing overridden) or --replace-frames; elsewhere never over frame files that
// `fracture render` did not write (app/run/output_folder.hpp's rule for runs).
std::string outputFolder(const RenderOptions& o, bool overridden) {
  const std::string out = !o.output.empty() ? o.output : overridden ? (fs::path(o.folder) / "render").string() : o.folder;
  ensureDirectory(out);
  if (fs::equivalent(out, o.folder)) {
    if (overridden && !o.replaceFrames)
      throw inputError("-o " + out + " is the run's own folder, and overridden frames would replace the run's: give " +
                       "another folder, or --replace-frames to replace them");
    return out;
  }
  const bool ours = fs::exists(fs::path(out) / kRenderMarkFile);
  std::error_code ec;
  fs::directory_iterator entries(out, ec);
  if (ec) throw Error(ErrorKind::Output, out + ": cannot read the folder: " + ec.message());
  for (const auto& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (frameNumber(name, frameExtensions()) < 0) continue;
    if (!entry.is_regular_file() || entry.is_symlink())
      throw inputError(entry.path().string() + ": is not a file but is named like a frame: move it away or give " +
                       "another folder with -o");
    if (!ours)
      throw inputError(out + ": holds " + name + " but no " + kRenderMarkFile + ", so fracture render did not " +
                       "write it and would replace it: give an empty folder with -o, or move the files away");
  }
  writeFileAtomically((fs::path(out) / kRenderMarkFile).string(),
                      "frames drawn by `fracture render` from " + o.folder + "\n");
  return out;
}

// One saved frame as the run drew it: its surfaces and the obstacles at its poses.
struct SavedFrame {
  std::vector<BodySurface> surfaces;
  std::vector<render::SurfaceMesh> obstacles;
};

SavedFrame loadFrame(const std::string& dir, const RenderManifest& m, const LoggedFrame& f) {
  SavedFrame s;
  s.surfaces = readPly(framePath(dir, f.frame, "ply"), m.bodies.size());
  if (f.obstacles.size() != m.obstacles.size())
    throw inputError((fs::path(dir) / kRunLogFile).string() + ": frame " + std::to_string(f.frame) + " has " +
                     std::to_string(f.obstacles.size()) + " obstacle poses, the manifest " +
                     std::to_string(m.obstacles.size()) + " obstacles");
  for (std::size_t i = 0; i < f.obstacles.size(); ++i)
    s.obstacles.push_back(placedObstacle(m.obstacleShapes[i], f.obstacles[i].position, f.obstacles[i].orientation));
  return s;
}

// The logged frames by number; throws when the folder is not a run or has none yet.
std::map<int, LoggedFrame> loggedFrames(const std::string& dir) {
  if (!fs::is_directory(dir)) throw inputError(dir + ": no such folder (give a run's output folder)");
  const std::string log = (fs::path(dir) / kRunLogFile).string();
  if (!fs::exists(log)) throw inputError(dir + ": not a run's output folder (no " + kRunLogFile + ")");
  std::map<int, LoggedFrame> frames;
  for (LoggedFrame& f : readLoggedFrames(log)) frames[f.frame] = std::move(f);
  if (frames.empty()) throw inputError(log + ": no frame written yet: nothing to render");
  return frames;
}

}  // namespace

bool parseFrameRange(const std::string& text, int last, int& first, int& end, std::string& error) {
  const std::size_t colon = text.find(':');
  const std::string_view a = std::string_view(text).substr(0, colon);
  const std::string_view b = colon == std::string::npos ? a : std::string_view(text).substr(colon + 1);
  end = last;
  if (!parseInt(a, first) || (!(colon != std::string::npos && b.empty()) && !parseInt(b, end)) || first < 0 ||
      end < first) {
    error = "must be A:B (frames A to B, both included), A: (A to the last) or N, with 0 <= A <= B; got '" + text + "'";
    return false;
  }
  if (end > last) {
    error = text + " asks for frames up to " + std::to_string(end) + ", but the run has frames 0 to " +
            std::to_string(last) + " so far";
    return false;
  }
  return true;
}

// The automatic camera: framed on frame 0, as the run framed it, or with `whole_run` on
// the union of every saved frame's bounds, so no piece leaves the picture however far
// it flies or rolls in a long run.
void frameRunCamera(FrameRenderer& renderer, const std::string& folder, const RenderManifest& manifest,
                    const std::map<int, LoggedFrame>& logged, bool wholeRun) {
  if (!logged.count(0)) throw inputError(folder + ": frame 0 is not in the run log: the camera cannot be framed");
  render::Bounds bounds;
  for (const auto& [k, entry] : logged) {
    if (k > 0 && !wholeRun) break;
    if (k > 0 && !fs::exists(framePath(folder, k, "ply"))) continue;  // not saved: nothing to frame
    const SavedFrame frame = loadFrame(folder, manifest, entry);
    const render::Bounds b = render::computeBounds(frameMeshes(frame.surfaces, frame.obstacles));
    if (b.empty()) continue;
    bounds.extend(b.min);
    bounds.extend(b.max);
  }
  renderer.frameCamera(bounds);
}

int renderCommand(const RenderOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const std::map<int, LoggedFrame> logged = loggedFrames(o.folder);
  const RenderManifest manifest = readRenderManifest(o.folder);
  const int last = logged.rbegin()->first;
  int first = 0, end = last;
  std::string error;
  if (!o.frames.empty() && !parseFrameRange(o.frames, last, first, end, error))
    throw inputError("--frames " + error + " (" + o.folder + ")");
  for (int k = first; k <= end; ++k)
    if (!logged.count(k) || !fs::exists(framePath(o.folder, k, "ply")))
      throw inputError(framePath(o.folder, k, "ply") + ": missing: the run saved no surfaces for frame " +
                       std::to_string(k) + " (its outputs need ply to be rendered again)");
  const RenderSpec spec = renderSpecOf(o, manifest);
  render::RenderSettings settings = spec.settings;
  bool cameraAuto = spec.cameraAuto;
  applyRenderOverrides(settings, o.width, o.height, o.spp, o.backend);
  applyCamera(o.camera, settings, cameraAuto);
  const bool overridden = !o.camera.empty() || o.width > 0 || o.spp > 0 || !o.backend.empty() || !o.scene.empty();
  const std::string out = outputFolder(o, overridden);
  FrameRenderer renderer(manifest.scene,
                         frameSettings(settings, spec, manifest.bodies, manifest.materials, manifest.floor),
                         manifest.materials, cameraAuto);
  if (cameraAuto) frameRunCamera(renderer, o.folder, manifest, logged, o.camera == kWholeRun);
  const int count = end - first + 1;
  for (int k = first; k <= end; ++k) {
    const SavedFrame frame = loadFrame(o.folder, manifest, logged.at(k));
    const std::string path = framePath(out, k, "png");
    renderer.renderFrame(frame.surfaces, frame.obstacles, k, logged.at(k).time, path);
    if (!o.quiet) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const int done = k - first + 1;
      std::cerr << "wrote " << path << " (" << done << "/" << count << ", elapsed " << formatSeconds(elapsed)
                << ", ETA " << formatSeconds(elapsed * (count - done) / done) << ")\n";
    }
  }
  if (!o.quiet)
    std::cerr << "rendered frames " << first << " to " << end << " of " << o.folder << " into " << out << " at "
              << settings.width << "x" << settings.height << ", " << settings.samplesPerPixel << " samples per pixel\n";
  return 0;
}

}  // namespace fracture::app
