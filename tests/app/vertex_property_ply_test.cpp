// The ASCII PLY reader of a per-vertex property (app/scene/vertex_property_ply.hpp):
// the property's values at the vertices, polygons as fans, other elements skipped, and
// malformed files named with their line.
#include "app/scene/vertex_property_ply.hpp"

#include <gtest/gtest.h>

#include "sim/error.hpp"

namespace fracture::app {
namespace {

const char* kQuad =
    "ply\r\n"
    "format ascii 1.0\r\n"
    "comment a unit square as one quad, with a colour the reader skips\r\n"
    "element vertex 4\r\n"
    "property float x\r\nproperty float y\r\nproperty float z\r\n"
    "property uchar red\r\n"
    "property float toughness\r\n"
    "element face 1\r\n"
    "property list uchar int vertex_indices\r\n"
    "property uchar flags\r\n"
    "element edge 1\r\n"
    "property int vertex1\r\nproperty int vertex2\r\n"
    "end_header\r\n"
    "0 0 0 255 0.5\r\n"
    "1 0 0 255 1.5\r\n"
    "1 1 0 255 2\r\n"
    "0 1 0 255 1e-1\r\n"
    "4 0 1 2 3 7\r\n"
    "0 1\r\n";

TEST(VertexPropertyPly, ReadsTheNamedPropertyAndSplitsPolygonsIntoFans) {
  const PropertySurface s = parseVertexPropertyPly(kQuad, "q.ply", "toughness", 2.0);
  ASSERT_EQ(s.values.size(), 4u);
  EXPECT_EQ(s.values[0], 0.5);
  EXPECT_EQ(s.values[3], 0.1);
  EXPECT_EQ(s.valueLine[0], 17);  // the first vertex line follows the 16-line header
  EXPECT_EQ(s.surface.vertices[2], sim::Vec3(2, 2, 0));  // scaled
  ASSERT_EQ(s.surface.triangles.size(), 2u);
  EXPECT_EQ(s.surface.triangles[1], (std::array<int32_t, 3>{0, 2, 3}));
}

std::string errorOf(const std::string& text, const std::string& property = "toughness") {
  try {
    parseVertexPropertyPly(text, "q.ply", property, 1.0);
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), 2);
    return e.what();
  }
  return "no error";
}

std::string with(std::string s, const std::string& from, const std::string& to) {
  return s.replace(s.find(from), from.size(), to);
}

TEST(VertexPropertyPly, MalformedFilesNameTheLineAndWhatWasExpected) {
  EXPECT_EQ(errorOf(kQuad, "strength"),
            "q.ply:4: the vertex element has no property 'strength' (it has x, y, z, red, toughness)");
  EXPECT_EQ(errorOf(with(kQuad, "format ascii 1.0", "format binary_little_endian 1.0")),
            "q.ply:2: expected 'format ascii 1.0': binary PLY is not read (save the file as ASCII)");
  EXPECT_EQ(errorOf(with(kQuad, "1 1 0 255 2", "1 1 0 255 two")), "q.ply:19: expected a finite number, got 'two'");
  EXPECT_EQ(errorOf(with(kQuad, "1 1 0 255 2", "1 1 0 255")), "q.ply:19: too few numbers for element 'vertex'");
  EXPECT_EQ(errorOf(with(kQuad, "4 0 1 2 3 7", "4 0 1 2 4 7")), "q.ply:21: vertex index 4 is not one of the 4 vertices");
  EXPECT_EQ(errorOf(with(kQuad, "4 0 1 2 3 7", "3 0 1 1 7")),
            "q.ply:21: the face is degenerate (no area): its nearest points are undefined");
  EXPECT_EQ(errorOf(with(kQuad, "0 1\r\n", "")), "q.ply:21: the file ends inside element 'edge'");
  EXPECT_EQ(errorOf("solid x\n"), "q.ply:1: expected 'ply' (not a PLY file)");
}

}  // namespace
}  // namespace fracture::app
