// Per-face material slots (SurfaceMesh::faceMaterial, render/render_geometry.cpp): a body
// of several materials draws each outer face in its own slot's look, crack faces keep
// the fracture look, and both backends show the two looks where the faces are.
#include "render/render_geometry.hpp"
#include "render/renderer.hpp"
#include "render/render_test_util.hpp"
#include "render/test_meshes.hpp"

#include <gtest/gtest.h>

namespace fracture::render {
namespace {

// A box whose -x and +x faces (triangles 0-3) are slot 1, the others slot 0; its -y
// face (triangles 4, 5) is a crack face.
SurfaceMesh twoMaterialBox() {
  SurfaceMesh box = testing::makeBox({-1, -1, -1}, {1, 1, 1}, 0.0f, /*fractureFace=*/2);
  box.material = 0;
  box.faceMaterial.assign(box.triangles.size(), 0);
  for (int t = 0; t < 4; ++t) box.faceMaterial[t] = 1;
  return box;
}

RenderSettings twoLooks() {
  RenderSettings s = testing::smallSettings();
  Material red = s.tagMaterials[0], blue = s.tagMaterials[0];
  red.baseColor = {0.6f, 0.05f, 0.05f};
  blue.baseColor = {0.05f, 0.05f, 0.6f};
  s.bodyMaterials = {red, blue};
  return s;
}

TEST(RenderGeometry, EachOuterFaceTakesItsOwnSlotAndCrackFacesTheFractureLook) {
  const SurfaceMesh box = twoMaterialBox();
  const RenderGeometry g = buildRenderGeometry(std::span(&box, 1), twoLooks());
  ASSERT_EQ(g.materialSlot.size(), 12u);
  for (std::size_t t = 0; t < 12; ++t) {
    const uint16_t want = box.tags[t] == SurfaceTag::Fracture ? uint16_t(SurfaceTag::Fracture)
                                                              : uint16_t(kSurfaceTagCount + box.faceMaterial[t]);
    EXPECT_EQ(g.materialSlot[t], want) << t;
  }
  // -1, or a slot past the body looks: the tag's own look.
  SurfaceMesh byTag = box;
  byTag.faceMaterial[0] = -1;
  byTag.faceMaterial[1] = 7;
  const RenderGeometry h = buildRenderGeometry(std::span(&byTag, 1), twoLooks());
  EXPECT_EQ(h.materialSlot[0], uint16_t(SurfaceTag::Outer));
  EXPECT_EQ(h.materialSlot[1], uint16_t(SurfaceTag::Outer));
  // One entry per triangle, or none.
  SurfaceMesh bad = box;
  bad.faceMaterial.pop_back();
  EXPECT_THROW(buildRenderGeometry(std::span(&bad, 1), twoLooks()), std::invalid_argument);
}

// Seen along +x from the -x side the box shows its -x face (slot 1, blue); turned to
// look along +z from above it shows its top (slot 0, red). Mean colour of the middle
// of the image: the named look's channel must dominate by 2x (lighting scales all
// three channels alike; the sky's blue fill is far below that).
TEST(RenderGeometry, BothBackendsDrawEachFaceInItsSlotsLook) {
  const SurfaceMesh box = twoMaterialBox();
  for (Backend backend : testing::availableBackends()) {
    auto renderer = makeRenderer(backend);
    for (const bool side : {true, false}) {
      RenderSettings s = twoLooks();
      s.ground.enabled = false;
      s.camera.mode = CameraSettings::Mode::Manual;
      s.camera.position = side ? Eigen::Vector3f(-6, 0.01f, 0.01f) : Eigen::Vector3f(0.01f, 0.01f, 6);
      s.camera.lookAt = Eigen::Vector3f::Zero();
      s.camera.up = side ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitY();
      const Image image = renderer->render(std::span(&box, 1), s);
      double sum[3] = {0, 0, 0};
      for (int y = image.height / 2 - 4; y < image.height / 2 + 4; ++y)
        for (int x = image.width / 2 - 4; x < image.width / 2 + 4; ++x)
          for (int c = 0; c < 3; ++c) sum[c] += image.pixel(x, y)[c];
      if (side)
        EXPECT_GT(sum[2], 2 * sum[0]) << backendName(backend) << ": the -x face should be slot 1 (blue)";
      else
        EXPECT_GT(sum[0], 2 * sum[2]) << backendName(backend) << ": the top should be slot 0 (red)";
    }
  }
}

}  // namespace
}  // namespace fracture::render
