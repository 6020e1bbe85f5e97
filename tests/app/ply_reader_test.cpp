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
  }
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
  EXPECT_NE(message(bad, 1).find("f.ply:13: expected a vertex"), std::string::npos) << message(bad, 1);
}
