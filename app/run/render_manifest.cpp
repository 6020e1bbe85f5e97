#include "app/run/render_manifest.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <filesystem>

#include "app/run/atomic_file.hpp"
#include "app/run/frame_renderer.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/output_folder.hpp"
#include "app/run/ply_reader.hpp"
#include "app/run/ply_writer.hpp"
#include "app/scene/render_settings_loader.hpp"
#include "render/renderer.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

// The render section as the run drew with it: the scene's own text, with the size,
// samples and backend the command line may have changed written in.
YAML::Node renderSection(const Scene& scene, const render::RenderSettings& s) {
  YAML::Node section = scene.render.section.empty() ? YAML::Node() : YAML::Load(scene.render.section);
  if (!section.IsMap()) section = YAML::Node(YAML::NodeType::Map);
  YAML::Node size(YAML::NodeType::Sequence);
  size.SetStyle(YAML::EmitterStyle::Flow);
  size.push_back(s.width);
  size.push_back(s.height);
  section["resolution"] = size;
  section["spp"] = s.samplesPerPixel;
  section["backend"] = render::backendName(s.backend);
  return section;
}

// The shortest text of a float, which std::from_chars reads back to the same bits.
std::string floatText(float v) {
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, v).ptr);
}

}  // namespace

void writeRenderManifest(const std::string& dir, const Scene& scene, const render::RenderSettings& settings,
                         const BuiltWorld& built) {
  const std::vector<collide::RigidContact*>& obstacles = built.parts.obstacles;
  namespace fs = std::filesystem;
  YAML::Node root(YAML::NodeType::Map);
  root["format"] = kRenderManifestFormat;
  root["version"] = kRenderManifestVersion;
  root["scene"] = scene.name;
  YAML::Node bodies(YAML::NodeType::Sequence);
  for (const std::string& name : bodyNames(scene)) bodies.push_back(name);
  root["bodies"] = bodies;
  YAML::Node materials(YAML::NodeType::Sequence);
  for (const std::vector<std::string>& names : materialNames(built.world)) {
    YAML::Node list(YAML::NodeType::Sequence);
    list.SetStyle(YAML::EmitterStyle::Flow);
    for (const std::string& name : names) list.push_back(name);
    materials.push_back(list);
  }
  root["materials"] = materials;
  if (const std::optional<float> floor = floorHeight(scene)) root["floor"] = floatText(*floor);
  YAML::Node names(YAML::NodeType::Sequence);
  std::vector<BodySurface> shapes;
  for (const collide::RigidContact* o : obstacles) {
    names.push_back(std::string(o->name()));
    const render::SurfaceMesh m = obstacleShape(o->settings().shape);
    shapes.push_back({m.positions, m.triangles, std::vector<uint8_t>(m.triangles.size(), 0), {}});
  }
  root["obstacles"] = names;
  root["render"] = renderSection(scene, settings);
  // No obstacles, no shapes file (an earlier run's in the folder would only mislead).
  const fs::path shapesFile = fs::path(dir) / kObstacleShapesFile;
  if (shapes.empty())
    removeRunFile(shapesFile);
  else
    writeFileAtomically(shapesFile.string(), plyBytes(shapes));
  writeFileAtomically((fs::path(dir) / kRenderManifestFile).string(),
                      "# What `fracture render` needs to draw this run's frames again (docs/render.md).\n" +
                          YAML::Dump(root) + "\n");
}

RenderManifest readRenderManifest(const std::string& dir) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(dir) / kRenderManifestFile).string();
  if (!fs::exists(path))
    throw inputError(dir + ": no " + kRenderManifestFile + " (what re-rendering needs): the run was saved by a " +
                     "fracture older than `fracture render` (manifest version " + std::to_string(kRenderManifestVersion) +
                     "); run the scene again to re-render it");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw inputError(path + ": not readable YAML: " + e.what());
  }
  RenderManifest m;
  try {
    if (!root.IsMap() || !root["format"] || root["format"].as<std::string>() != kRenderManifestFormat)
      throw inputError(path + ": not a render manifest (no 'format: " + kRenderManifestFormat + "')");
    const int version = root["version"] ? root["version"].as<int>() : 0;
    if (version < 1 || version > kRenderManifestVersion)
      throw inputError(path + ": manifest version " + std::to_string(version) + ", this fracture reads versions 1 to " +
                       std::to_string(kRenderManifestVersion) +
                       (version > kRenderManifestVersion ? ": render it with the fracture that ran it" : ""));
    m.scene = root["scene"].as<std::string>();
    for (const auto& b : root["bodies"]) m.bodies.push_back(b.as<std::string>());
    // Version 1 has no material names: each body is drawn in its one look.
    for (const auto& b : root["materials"]) {
      m.materials.emplace_back();
      for (const auto& name : b) m.materials.back().push_back(name.as<std::string>());
    }
    if (!m.materials.empty() && m.materials.size() != m.bodies.size())
      throw inputError(path + ": materials: expected one list per body (" + std::to_string(m.bodies.size()) +
                       "), got " + std::to_string(m.materials.size()));    for (const auto& o : root["obstacles"]) m.obstacles.push_back(o.as<std::string>());
    if (root["floor"]) {
      const std::string text = root["floor"].as<std::string>();
      float floor = 0;
      if (std::from_chars(text.data(), text.data() + text.size(), floor).ptr != text.data() + text.size())
        throw inputError(path + ": floor: expected a number, got '" + text + "'");
      m.floor = floor;
    }
  } catch (const YAML::Exception& e) {
    throw inputError(path + ": damaged manifest: " + e.what());
  }
  const YAML::Node section = root["render"];
  m.render = loadRenderSpec(path, &section);
  const std::vector<BodySurface> shapes =
      m.obstacles.empty() ? std::vector<BodySurface>{}
                          : readPly((fs::path(dir) / kObstacleShapesFile).string(), m.obstacles.size());
  for (const BodySurface& s : shapes) {
    render::SurfaceMesh mesh;
    mesh.positions = s.vertices;
    mesh.triangles = s.triangles;
    mesh.tags.assign(s.triangles.size(), render::SurfaceTag::Obstacle);
    mesh.material = -1;
    m.obstacleShapes.push_back(std::move(mesh));
  }
  return m;
}

}  // namespace fracture::app
