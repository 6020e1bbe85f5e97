// The surface PLY reader gives back what the writer was given, bit for bit, and names
// the file and line of what it cannot read.
#include <gtest/gtest.h>

#include <random>

#include "app/run/ply_reader.hpp"
#include "app/run/ply_writer.hpp"
#include "sim/error.hpp"

using fracture::app::BodySurface;

namespace {

// A body of `faces` random triangles over `vertices` random floats of mixed magnitude
// (every vertex used, as the writer's compacted surfaces are).
BodySurface randomBody(std::mt19937& rng, int vertices, int faces) {
  std::uniform_real_distribution<float> x(-1, 1);
  std::uniform_int_distribution<int> scale(-12, 3);
  BodySurface s;
  for (int v = 0; v < vertices; ++v)
    s.vertices.emplace_back(std::ldexp(x(rng), scale(rng)), x(rng), std::ldexp(x(rng), scale(rng)));
  std::uniform_int_distribution<uint32_t> id(0, uint32_t(vertices - 1));
  for (int f = 0; f < faces; ++f) {
    const uint32_t a = f < vertices ? uint32_t(f) : id(rng);  // the first faces use every vertex
    s.triangles.push_back({a, id(rng), id(rng)});
    s.fracture.push_back(uint8_t(f % 3 == 0));
    s.material.push_back(uint8_t(f % 5 == 0 ? 255 : f % 2));  // 255: the largest index
  }
  return s;
}

}  // namespace

TEST(PlyReader, ReadsBackTheWrittenSurfacesBitForBit) {
  std::mt19937 rng(7);
  // Body 1 has no faces (a body can lose none, but the reader must keep its slot).
  const std::vector<BodySurface> written = {randomBody(rng, 40, 60), BodySurface{}, randomBody(rng, 25, 30)};
  const std::vector<BodySurface> read = fracture::app::parsePly(fracture::app::plyBytes(written), "t.ply", 3);
  ASSERT_EQ(read.size(), 3u);
  for (std::size_t b = 0; b < 3; ++b) {
    ASSERT_EQ(read[b].vertices.size(), written[b].vertices.size()) << b;
    for (std::size_t v = 0; v < read[b].vertices.size(); ++v)
      EXPECT_TRUE((read[b].vertices[v].array() == written[b].vertices[v].array()).all()) << b << " " << v;
    EXPECT_EQ(read[b].triangles, written[b].triangles) << b;
    EXPECT_EQ(read[b].fracture, written[b].fracture) << b;
    EXPECT_EQ(read[b].material, written[b].material) << b;
  }
}

// A run saved before the material index (no `property uchar material`, six numbers a
// face) still reads, with every face's material 0, so `fracture render` redraws it.
TEST(PlyReader, ReadsTheFormatBeforeTheMaterialIndexAsMaterialZero) {
  std::mt19937 rng(11);
  BodySurface body = randomBody(rng, 6, 8);
  std::string text = fracture::app::plyBytes({body});
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("body index, fracture flag and material index per face", "body index and fracture flag per face");
  replace("property uchar material\n", "");
  // Drop each face line's last number (its material).
  std::size_t at = text.find("end_header\n") + 11;
  for (int v = 0; v < 6; ++v) at = text.find('\n', at) + 1;
  for (int f = 0; f < 8; ++f) {
    const std::size_t end = text.find('\n', at);
    const std::size_t space = text.rfind(' ', end);
    text.erase(space, end - space);
    at = text.find('\n', space) + 1;
  }
  const std::vector<BodySurface> read = fracture::app::parsePly(text, "old.ply", 1);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].triangles, body.triangles);
  EXPECT_EQ(read[0].fracture, body.fracture);
  EXPECT_EQ(read[0].material, std::vector<uint8_t>(8, 0));
}

TEST(PlyReader, RefusesWhatTheWriterNeverWritesNamingFileAndLine) {
  std::mt19937 rng(3);
  const std::string good = fracture::app::plyBytes({randomBody(rng, 4, 4)});
  auto message = [](const std::string& text, std::size_t bodies) {
    try {
      fracture::app::parsePly(text, "f.ply", bodies);
    } catch (const fracture::Error& e) {
      EXPECT_EQ(e.exitCode(), 2);
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("ply\nformat binary_little_endian 1.0\n", 1).find("f.ply:2: expected 'format ascii 1.0'"),
            std::string::npos);
  EXPECT_NE(message(good, 0).find("one of the run's 0 bodies"), std::string::npos);
  EXPECT_NE(message(good.substr(0, good.size() - 10), 1).find("f.ply:"), std::string::npos);
  std::string bad = good;
  bad.replace(bad.find("end_header\n") + 11, 1, "x");
  EXPECT_NE(message(bad, 1).find("f.ply:14: expected a vertex"), std::string::npos) << message(bad, 1);
}
