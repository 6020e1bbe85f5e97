// The render manifest a run writes reads back to what the frames were drawn with.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/run/frame_renderer.hpp"
#include "app/run/obstacle_surface.hpp"
#include "app/run/render_manifest.hpp"
#include "app/run/world_builder.hpp"
#include "sim/error.hpp"

namespace fs = std::filesystem;
using namespace fracture::app;

namespace {

const char* kScene = R"(name: manifest
duration: 0.01
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - name: "block: one"
    shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.05
    material: m
    position: [0, 0, 0.3]
obstacles:
  - {type: plane, point: [0, 0, -0.125]}
  - {type: box, name: crate, size: [0.2, 0.1, 0.05], position: [0.3, 0, 0.1]}
  - {type: sphere, name: ball, radius: 0.05, position: [-0.3, 0, 0.1]}
render:
  spp: 3
  exposure: 1.3
  camera: {position: [1, -1, 0.5], look_at: [0, 0, 0.1], fov_deg: 41.5}
  sun: {direction: [0.1, 0.2, 0.9], intensity: 0.7}
  bodies:
    "block: one": {color: [0.1, 0.2, 0.3], roughness: 0.25}
)";

void expectSameMaterial(const fracture::render::Material& a, const fracture::render::Material& b) {
  EXPECT_EQ(a.baseColor, b.baseColor);
  EXPECT_EQ(a.roughness, b.roughness);
  EXPECT_EQ(a.specular, b.specular);
  EXPECT_EQ(a.glassLike, b.glassLike);
}

}  // namespace

TEST(RenderManifest, ReadsBackTheRunsLookBodiesFloorAndObstacles) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_manifest_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  Scene scene = parseScene(kScene, (dir / "s.yaml").string());
  BuiltWorld built = buildWorld(scene);
  fracture::render::RenderSettings settings = scene.render.settings;
  settings.width = 200;  // a run's --resolution 200x100 and --backend osmesa
  settings.height = 100;
  settings.backend = fracture::render::Backend::OSMesa;
  writeRenderManifest(dir.string(), scene, settings, built);
  const RenderManifest m = readRenderManifest(dir.string());
  EXPECT_EQ(m.scene, "manifest");
  EXPECT_EQ(m.bodies, std::vector<std::string>{"block: one"});
  EXPECT_EQ(m.materials, materialNames(built.world));
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].size(), 1u);
  ASSERT_TRUE(m.floor.has_value());
  EXPECT_EQ(*m.floor, *floorHeight(scene));
  EXPECT_EQ(m.obstacles, (std::vector<std::string>{"crate", "ball"}));
  // The shapes are the ones every frame places (bit for bit).
  ASSERT_EQ(m.obstacleShapes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const fracture::render::SurfaceMesh want = obstacleShape(built.parts.obstacles[i]->settings().shape);
    EXPECT_EQ(m.obstacleShapes[i].positions, want.positions) << i;
    EXPECT_EQ(m.obstacleShapes[i].triangles, want.triangles) << i;
    EXPECT_EQ(m.obstacleShapes[i].tags, want.tags) << i;
    EXPECT_EQ(m.obstacleShapes[i].material, want.material) << i;
  }
  // The render section: the scene's, with the run's overrides written in.
  const fracture::render::RenderSettings& r = m.render.settings;
  EXPECT_EQ(r.width, 200);
  EXPECT_EQ(r.height, 100);
  EXPECT_EQ(r.backend, fracture::render::Backend::OSMesa);
  EXPECT_EQ(r.samplesPerPixel, 3);
  EXPECT_EQ(r.exposure, scene.render.settings.exposure);
  EXPECT_FALSE(m.render.cameraAuto);
  EXPECT_EQ(r.camera.position, scene.render.settings.camera.position);
  EXPECT_EQ(r.camera.lookAt, scene.render.settings.camera.lookAt);
  EXPECT_EQ(r.camera.verticalFovDegrees, 41.5f);
  EXPECT_EQ(r.sun.direction, scene.render.settings.sun.direction);
  EXPECT_EQ(r.sun.intensity, scene.render.settings.sun.intensity);
  ASSERT_EQ(m.render.bodyMaterials.count("block: one"), 1u);
  expectSameMaterial(m.render.bodyMaterials.at("block: one"), scene.render.bodyMaterials.at("block: one"));
  fs::remove_all(dir);
}

TEST(RenderManifest, RefusesAMissingOrNewerManifestNamingTheFolder) {
  const fs::path dir = fs::temp_directory_path() / ("fracture_manifest_old_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto message = [&] {
    try {
      readRenderManifest(dir.string());
    } catch (const fracture::Error& e) {
      EXPECT_EQ(e.exitCode(), 2);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message().find(dir.string() + ": no render.yaml"), std::string::npos) << message();
  std::ofstream(dir / "render.yaml") << "format: fracture-render\nversion: 3\n";
  EXPECT_NE(message().find("manifest version 3, this fracture reads versions 1 to 2"), std::string::npos) << message();
  std::ofstream(dir / "render.yaml") << "format: something-else\n";
  EXPECT_NE(message().find("not a render manifest"), std::string::npos) << message();
  fs::remove_all(dir);
}
