// The frame files as third-party tools read them: meshio (python3-meshio) reads every
// mesh output with its labels, VTK (python3-vtk9) reads the .vtu with every field. Each
// test skips, naming the package, when its reader is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "app/run/ply_writer.hpp"
#include "support/python_reader.hpp"

namespace fs = std::filesystem;
using namespace fracture;

namespace {

// Two bodies, tetrahedron surfaces with some faces marked as crack surface.
std::vector<app::BodySurface> twoTetrahedra() {
  std::vector<app::BodySurface> out(2);
  for (int b = 0; b < 2; ++b) {
    app::BodySurface& s = out[b];
    const float dx = 2.0f * float(b);
    s.vertices = {{dx + 0.f, 0.f, 0.f}, {dx + 1.f, 0.f, 0.f}, {dx + 0.f, 1.f, 0.f}, {dx + 0.1f, 0.2f, 1.f / 3.f}};
    s.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{1, 2, 3}}, {{0, 3, 2}}};
    s.fracture = b == 0 ? std::vector<uint8_t>{0, 1, 0, 0} : std::vector<uint8_t>{1, 1, 0, 0};
  }
  return out;
}

std::string words(const std::vector<int>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? " " : "") << v[i];
  return o.str();
}

fs::path scratchDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("fracture_readers_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

// meshio reads the frame PLY with the triangles, the exact float coordinates and the
// `body` and `fracture` labels of every face, in order.
TEST(MeshReaders, MeshioReadsPlyWithLabels) {
  const auto python = test::pythonWith("meshio");
  if (!python) GTEST_SKIP() << "meshio is not installed (apt-get install python3-meshio): PLY not checked";
  const fs::path dir = scratchDir("ply");
  const auto surfaces = twoTetrahedra();
  app::writePly((dir / "f.ply").string(), surfaces);
  const auto r = test::runPython(*python, R"(
import sys, meshio, numpy as np
m = meshio.read(sys.argv[1])
print(len(m.points), " ".join(c.type + ":" + str(len(c.data)) for c in m.cells))
print(" ".join(str(int(v)) for v in np.concatenate(m.cell_data["body"])))
print(" ".join(str(int(v)) for v in np.concatenate(m.cell_data["fracture"])))
print(repr(float(m.points[3][2])), " ".join(str(int(i)) for i in m.cells[0].data[5]))
)",
                                 {(dir / "f.ply").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::istringstream lines(r.output);
  std::string points, bodies, fracture, last;
  std::getline(lines, points);
  std::getline(lines, bodies);
  std::getline(lines, fracture);
  std::getline(lines, last);
  EXPECT_EQ(points, "8 triangle:8");
  EXPECT_EQ(bodies, words({0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(fracture, words({0, 1, 0, 0, 1, 1, 0, 0}));
  // 1/3 as a float reads back as the same float; the second body's face 1 is shifted by
  // the first body's four vertices.
  std::istringstream tail(last);
  double z = 0;
  std::string rest;
  tail >> z;
  std::getline(tail >> std::ws, rest);
  EXPECT_EQ(z, double(1.f / 3.f));
  EXPECT_EQ(rest, "4 5 7");
  fs::remove_all(dir);
}
