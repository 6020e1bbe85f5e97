// The looks of a body's materials (app/run/material_looks.hpp): one slot per (body,
// material) in order; `render: by_material:` wins over the body's look, a region's
// material without one gets the palette; every surface face carries its element's
// material through the frame PLY and the render manifest, so `fracture run` and
// `fracture render` draw a wall of two materials alike, with the region in its own colour.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/run/frame_surface.hpp"
#include "app/run/material_looks.hpp"
#include "app/run/world_builder.hpp"
#include "app/scene/scene.hpp"
#include "render/png_io.hpp"
#include "support/file_text.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace fracture::app {
namespace {

render::Material look(float r, float g, float b) {
  render::Material m;
  m.baseColor = {r, g, b};
  return m;
}

TEST(MaterialLooks, OneSlotPerBodyMaterialInOrderAndTheNamedLookWins) {
  const BodyMaterialNames names = {{"mortar", "brick"}, {"steel"}, {}};
  EXPECT_EQ(materialSlot(names, 0, 0), 0);
  EXPECT_EQ(materialSlot(names, 0, 1), 1);
  EXPECT_EQ(materialSlot(names, 1, 0), 2);
  EXPECT_EQ(materialSlot(names, 2, 0), 3);  // a body without names: one look
  EXPECT_EQ(materialSlot(names, 3, 0), 4);  // past the names: one look each
  RenderSpec spec;
  spec.bodyMaterials["wall"] = look(0.1f, 0.2f, 0.3f);
  spec.materialLooks["steel"] = look(0.7f, 0.7f, 0.7f);
  const render::Material outer = look(0.5f, 0.5f, 0.5f);
  const auto looks = materialLooks(spec, {"wall", "post", "crate"}, names, outer);
  ASSERT_EQ(looks.size(), 4u);
  EXPECT_EQ(looks[0].baseColor, spec.bodyMaterials["wall"].baseColor);  // the body's own material: its look
  EXPECT_EQ(looks[1].baseColor, paletteLook(1, outer).baseColor);       // a region's without a named look
  EXPECT_NE(looks[1].baseColor, outer.baseColor);
  EXPECT_EQ(looks[2].baseColor, spec.materialLooks["steel"].baseColor);  // by_material wins
  EXPECT_EQ(looks[3].baseColor, outer.baseColor);
  // The named look wins over the body's look too.
  spec.materialLooks["mortar"] = look(0.9f, 0.8f, 0.7f);
  EXPECT_EQ(materialLooks(spec, {"wall"}, names, outer)[0].baseColor, spec.materialLooks["mortar"].baseColor);
  // Palette entries differ from each other.
  EXPECT_NE(paletteLook(1, outer).baseColor, paletteLook(2, outer).baseColor);
}

const char* kScene = R"(name: looks
duration: 0.01
frame_rate: 100
materials:
  mortar: {youngs_modulus: 1.0e6, poisson_ratio: 0.25, density: 1000}
  brick: {youngs_modulus: 2.0e7, poisson_ratio: 0.25, density: 2000}
bodies:
  - name: wall
    shape: {type: box, size: [0.4, 0.2, 0.2]}
    mesh_size: 0.04
    material: mortar
    position: [0, 0, 0.2]
    regions:
      - {shape: {type: box, size: [0.2, 0.3, 0.3], position: [0.1, 0, 0]}, material: brick}
render:
  resolution: [96, 64]
  spp: 1
  camera: {position: [0, -1.2, 0.3], look_at: [0, 0, 0.2], fov_deg: 35}
)";

fs::path scratch() { return fracture::test::scratchFolder("looks"); }

// Faces on x > h lie on brick elements and x < -h on mortar (h the mesh size: the
// element under a face reaches at most that far from it); counted from positions,
// not from the surface code.
TEST(MaterialLooks, EverySurfaceFaceCarriesItsElementsMaterial) {
  const fs::path dir = scratch();
  std::ofstream(dir / "looks.yaml") << kScene;
  const BuiltWorld built = buildWorld(loadScene((dir / "looks.yaml").string()));
  EXPECT_EQ(materialNames(built.world), (BodyMaterialNames{{"mortar", "brick"}}));
  const std::vector<BodySurface> surfaces = extractSurfaces(built.world);
  ASSERT_EQ(surfaces.size(), 1u);
  const BodySurface& s = surfaces[0];
  ASSERT_EQ(s.material.size(), s.triangles.size());
  int brick = 0, mortar = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const float x = (s.vertices[s.triangles[t][0]].x() + s.vertices[s.triangles[t][1]].x() +
                     s.vertices[s.triangles[t][2]].x()) / 3;
    if (x > 0.04f) {
      EXPECT_EQ(s.material[t], 1) << t;
      ++brick;
    }
    if (x < -0.04f) {
      EXPECT_EQ(s.material[t], 0) << t;
      ++mortar;
    }
  }
  EXPECT_GT(brick, 20);
  EXPECT_GT(mortar, 20);
  fs::remove_all(dir);
}

// Mean colour of a column band of the image.
std::array<double, 3> bandColour(const render::Rgb8Image& image, int x0, int x1) {
  std::array<double, 3> sum{0, 0, 0};
  for (int y = image.height / 3; y < 2 * image.height / 3; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) sum[c] += image.pixel(x, y)[c];
  return sum;
}

// The wall seen from the front: its +x half (brick, the palette's brick red) is redder
// than its -x half (mortar, the grey outer look) by a clear margin (red over blue 1.5x
// against about 1x); the run's frame and `fracture render`'s are the same bytes.
TEST(MaterialLooks, TheRunAndFractureRenderDrawTheRegionInItsOwnColour) {
  const fs::path dir = scratch();
  std::ofstream(dir / "looks.yaml") << kScene;
  const fs::path run = dir / "run";
  auto r = test::runFracture({"run", "-q", (dir / "looks.yaml").string(), "-o", run.string(), "--outputs", "png,ply"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string manifest = test::slurp(run / "render.yaml");
  EXPECT_NE(manifest.find("[mortar, brick]"), std::string::npos) << manifest;
  const render::Rgb8Image image = render::readPng((run / "frame_00000.png").string()).image;
  const auto left = bandColour(image, image.width / 2 - 20, image.width / 2 - 6);
  const auto right = bandColour(image, image.width / 2 + 6, image.width / 2 + 20);
  EXPECT_GT(right[0], 1.5 * right[2]) << "brick half not red";
  EXPECT_LT(left[0], 1.2 * left[2]) << "mortar half not grey";
  r = test::runFracture({"render", run.string(), "-q", "-o", (dir / "again").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* name : {"frame_00000.png", "frame_00001.png"})
    EXPECT_TRUE(test::slurp(run / name) == test::slurp(dir / "again" / name)) << name;
  fs::remove_all(dir);
}

// A named look for a material the scene does not have is an error naming the key.
TEST(MaterialLooks, ByMaterialNamingNoMaterialExitsTwo) {
  const fs::path dir = scratch();
  std::string text = kScene;
  text += "  by_material:\n    granite: {color: [0.3, 0.3, 0.3]}\n";
  std::ofstream(dir / "bad.yaml") << text;
  const auto r = test::runFracture({"check", (dir / "bad.yaml").string()});
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("render.by_material.granite names no material under materials:"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("bad.yaml:"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fracture::app
