// Obstacle surfaces (app/mesh_io/surface_file.hpp): a closed surface wound the right way
// encloses its volume; the same one inside out is refused, saying so.
#include "app/mesh_io/surface_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/error.hpp"

namespace fs = std::filesystem;
using namespace fracture;

namespace {

// A unit cube as OBJ, faces counter-clockwise seen from outside unless `insideOut`.
fs::path writeCube(const std::string& name, bool insideOut) {
  const fs::path p = fs::temp_directory_path() / (name + std::to_string(::getpid()) + ".obj");
  std::ofstream o(p);
  for (int i = 0; i < 8; ++i) o << "v " << (i & 1) << " " << (i >> 1 & 1) << " " << (i >> 2 & 1) << "\n";
  const int quads[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5}, {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& q : quads)
    if (insideOut)
      o << "f " << q[3] << " " << q[2] << " " << q[1] << " " << q[0] << "\n";
    else
      o << "f " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  return p;
}

}  // namespace

TEST(SurfaceFile, OutwardCubeEnclosesItsVolumeAndInsideOutIsRefused) {
  const fs::path good = writeCube("cube_out", false), bad = writeCube("cube_in", true);
  const app::TriangleSurface s = app::readSurfaceFile(good.string(), 2.0);
  app::requireClosedSurface(s, good.string());
  EXPECT_NEAR(app::signedVolume(s), 8.0, 1e-12);  // (2 m)^3
  EXPECT_NO_THROW(app::requireOutwardSurface(s, good.string()));

  const app::TriangleSurface inside = app::readSurfaceFile(bad.string(), 2.0);
  app::requireClosedSurface(inside, bad.string());  // closed and consistent, only the wrong way
  EXPECT_NEAR(app::signedVolume(inside), -8.0, 1e-12);
  try {
    app::requireOutwardSurface(inside, bad.string());
    ADD_FAILURE() << "an inside-out surface was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.exitCode(), 2);
    EXPECT_NE(std::string(e.what()).find(bad.string() + ": the surface is inside out: its signed volume is -8 m^3"),
              std::string::npos)
        << e.what();
  }
  fs::remove(good);
  fs::remove(bad);
}
