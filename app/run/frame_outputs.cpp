#include "app/run/frame_outputs.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/run/atomic_file.hpp"
#include "app/run/obj_writer.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/output_folder.hpp"
#include "app/run/ply_writer.hpp"
#include "app/run/vtu_writer.hpp"

namespace fracture::app {

namespace {

class PlyOutput : public FrameOutput {
public:
  const char* extension() const override { return "ply"; }
  void write(sim::World& world, const std::vector<BodySurface>& surfaces, int, const std::string& path) override {
    sim::ScopedStage t(world.times, "ply");
    writePly(path, surfaces);
  }
};

// The tetrahedral mesh with its fields, and the time series listing every frame so far.
class VtuOutput : public FrameOutput {
public:
  explicit VtuOutput(double frameRate) : frameRate_(frameRate) {}
  const char* extension() const override { return "vtu"; }
  void write(sim::World& world, const std::vector<BodySurface>&, int frame, const std::string& path) override {
    sim::ScopedStage t(world.times, "vtu");
    writeFileAtomically(path, vtuBytes(world));
    writeFileAtomically((std::filesystem::path(path).parent_path() / kPvdFile).string(), pvdBytes(frame, frameRate_));
  }

private:
  double frameRate_;
};

class ObjOutput : public FrameOutput {
public:
  const char* extension() const override { return "obj"; }
  void write(sim::World& world, const std::vector<BodySurface>& surfaces, int, const std::string& path) override {
    sim::ScopedStage t(world.times, "obj");
    if (!materialsWritten_) {
      writeFileAtomically((std::filesystem::path(path).parent_path() / kObjMaterialFile).string(), mtlBytes());
      materialsWritten_ = true;
    }
    std::vector<std::string> names;
    for (const sim::Body& b : world.bodies) names.push_back(b.name);
    writeFileAtomically(path, objBytes(surfaces, names));
  }

private:
  bool materialsWritten_ = false;
};

class PngOutput : public FrameOutput {
public:
  PngOutput(FrameRenderer& renderer, const std::vector<collide::RigidContact*>& obstacles)
      : renderer_(renderer), obstacles_(obstacles) {}
  const char* extension() const override { return "png"; }
  void write(sim::World& world, const std::vector<BodySurface>& surfaces, int frame,
             const std::string& path) override {
    const auto spent = renderer_.renderFrame(surfaces, obstacleMeshes(obstacles_), frame, world.time, path);
    world.times.add("render", spent.render);
    world.times.add("png", spent.png);
  }

private:
  FrameRenderer& renderer_;
  std::vector<collide::RigidContact*> obstacles_;
};

}  // namespace

std::string framePath(const std::string& dir, int frame, const std::string& extension) {
  char b[32];
  std::snprintf(b, sizeof b, "frame_%05d.", frame);
  return (std::filesystem::path(dir) / (b + extension)).string();
}

int frameNumber(const std::string& name, const std::vector<std::string>& extensions) {
  constexpr std::size_t kStem = 11;  // "frame_NNNNN"
  if (name.size() <= kStem + 1 || name.rfind("frame_", 0) != 0 || name[kStem] != '.') return -1;
  for (std::size_t i = 6; i < kStem; ++i)
    if (name[i] < '0' || name[i] > '9') return -1;
  for (const std::string& e : extensions)
    if (name.compare(kStem + 1, std::string::npos, e) == 0) return std::atoi(name.c_str() + 6);
  return -1;
}

const std::vector<std::string>& frameExtensions() {
  static const std::vector<std::string> all = {"ply", "png", "vtu", "obj"};
  return all;
}

void removeFramesAfter(const std::string& dir, int last) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    const bool runFile = name == "video.mp4" || (last < 0 && (name == kPvdFile || name == kObjMaterialFile));
    if (frameNumber(name, frameExtensions()) > last || runFile) removeRunFile(entry.path());
  }
}

std::vector<std::unique_ptr<FrameOutput>> makeFrameOutputs(const OutputSpec& formats, double frameRate,
                                                           FrameRenderer* renderer,
                                                           const std::vector<collide::RigidContact*>& obstacles) {
  std::vector<std::unique_ptr<FrameOutput>> outputs;
  if (formats.ply) outputs.push_back(std::make_unique<PlyOutput>());
  if (formats.vtu) outputs.push_back(std::make_unique<VtuOutput>(frameRate));
  if (formats.obj) outputs.push_back(std::make_unique<ObjOutput>());
  if (formats.png && renderer) outputs.push_back(std::make_unique<PngOutput>(*renderer, obstacles));
  return outputs;
}

}  // namespace fracture::app
