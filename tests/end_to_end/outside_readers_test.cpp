// The frame files as third-party tools read them: meshio (python3-meshio) reads every
// mesh output with its labels, VTK (python3-vtk9) reads the .vtu with every field. Each
// test skips, naming the package, when its reader is not installed.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "app/run/ply_writer.hpp"
#include "support/python_reader.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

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
    s.material = b == 0 ? std::vector<uint8_t>{0, 0, 0, 0} : std::vector<uint8_t>{2, 0, 1, 0};
  }
  return out;
}

std::string words(const std::vector<int>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? " " : "") << v[i];
  return o.str();
}

fs::path scratchDir(const std::string& name) { return fracture::test::freshScratchFolder("readers_" + name); }

}  // namespace

// meshio reads the frame PLY with the triangles, the exact float coordinates and the
// `body`, `fracture` and `material` labels of every face, in order.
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
print(" ".join(str(int(v)) for v in np.concatenate(m.cell_data["material"])))
print(repr(float(m.points[3][2])), " ".join(str(int(i)) for i in m.cells[0].data[5]))
)",
                                 {(dir / "f.ply").string()});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::istringstream lines(r.output);
  std::string points, bodies, fracture, material, last;
  std::getline(lines, points);
  std::getline(lines, bodies);
  std::getline(lines, fracture);
  std::getline(lines, material);
  std::getline(lines, last);
  EXPECT_EQ(points, "8 triangle:8");
  EXPECT_EQ(bodies, words({0, 0, 0, 0, 1, 1, 1, 1}));
  EXPECT_EQ(fracture, words({0, 1, 0, 0, 1, 1, 0, 0}));
  EXPECT_EQ(material, words({0, 0, 0, 0, 2, 0, 1, 0}));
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

namespace {

// key=value lines -> map.
std::map<std::string, std::string> keyValues(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (const std::size_t eq = line.find('='); eq != std::string::npos) out[line.substr(0, eq)] = line.substr(eq + 1);
  return out;
}

// tear_small for two frames (it tears in the first: 28 fragments at frame 1) with
// every mesh output, once for all the tests here.
const fs::path& tearRun() {
  static const fs::path dir = [] {
    const fs::path d = scratchDir("tear");
    const auto r = test::runFracture({"run", "-q", "--no-render", "--frames", "2", "--outputs", "ply,vtu,obj",
                                      FRACTURE_SOURCE_DIR "/scenes/regression/tear_small.yaml", "-o", d.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    return d;
  }();
  return dir;
}

// What a reader saw in frame `frame` of the tear run, and what run.jsonl says of it.
const char* kRunLogFacts = R"(
import json, sys
for line in open(sys.argv[1] + "/run.jsonl"):
    d = json.loads(line)
    if d.get("frame") == int(sys.argv[2]):
        print("log_nodes=%d" % d["nodes"]); print("log_elements=%d" % d["elements"])
        print("log_fragments=%d" % d["fragments"])
)";

}  // namespace

// VTK's own XML reader (as ParaView uses it) reads every field of the .vtu with the
// right shape, and the values hold what they mean: at frame 0 nothing has moved (zero
// displacement, every body one piece); the stress is symmetric to rounding; the
// fragment ids number exactly the fragments run.jsonl counts.
TEST(MeshReaders, VtkReadsVtuWithEveryField) {
  const auto python = test::pythonWith("vtkmodules.vtkIOXML");
  if (!python) GTEST_SKIP() << "VTK's Python module is not installed (apt-get install python3-vtk9): VTU not checked";
  const fs::path& dir = tearRun();
  for (const int frame : {0, 1}) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const auto r = test::runPython(*python, std::string(kRunLogFacts) + R"(
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np
r = vtkXMLUnstructuredGridReader()
r.SetFileName(sys.argv[1] + "/frame_%05d.vtu" % int(sys.argv[2]))
r.Update()
g = r.GetOutput()
print("points=%d" % g.GetNumberOfPoints()); print("cells=%d" % g.GetNumberOfCells())
print("tetra=%d" % sum(1 for i in range(g.GetNumberOfCells()) if g.GetCellType(i) == 10))
for data, names in ((g.GetPointData(), ("velocity", "displacement", "separation_over_threshold")),
                    (g.GetCellData(), ("stress", "fragment", "body"))):
    for n in names:
        a = data.GetArray(n)
        print("components_%s=%d" % (n, a.GetNumberOfComponents() if a else -1))
        print("finite_%s=%d" % (n, int(np.isfinite(vtk_to_numpy(a)).all()) if a else 0))
pd, cd = g.GetPointData(), g.GetCellData()
print("max_displacement=%r" % float(np.abs(vtk_to_numpy(pd.GetArray("displacement"))).max()))
s = vtk_to_numpy(cd.GetArray("stress")).reshape(-1, 3, 3)
print("stress_asymmetry=%r" % float(np.abs(s - s.transpose(0, 2, 1)).max() / max(np.abs(s).max(), 1e-300)))
f = vtk_to_numpy(cd.GetArray("fragment"))
print("fragment_ids=%d" % len(set(f.tolist()))); print("fragment_max=%d" % f.max())
print("max_separation=%r" % float(vtk_to_numpy(pd.GetArray("separation_over_threshold")).max()))
)",
                                   {dir.string(), std::to_string(frame)});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    auto v = keyValues(r.output);
    EXPECT_EQ(v["points"], v["log_nodes"]);
    EXPECT_EQ(v["cells"], v["log_elements"]);
    EXPECT_EQ(v["tetra"], v["cells"]);
    for (const auto& [name, components] : std::map<std::string, std::string>{
             {"velocity", "3"}, {"displacement", "3"}, {"separation_over_threshold", "1"},
             {"stress", "9"}, {"fragment", "1"}, {"body", "1"}}) {
      EXPECT_EQ(v["components_" + name], components) << name;
      EXPECT_EQ(v["finite_" + name], "1") << name;
    }
    // Ids 0..count-1, each used: as many distinct ids as fragments.
    EXPECT_EQ(v["fragment_ids"], v["log_fragments"]);
    EXPECT_EQ(std::stoi(v["fragment_max"]) + 1, std::stoi(v["log_fragments"]));
    // sigma = 2 (S + Sv) with S and Sv symmetric: asymmetric only by rounding.
    EXPECT_LT(std::stod(v["stress_asymmetry"]), 1e-12);
    if (frame == 0) {
      EXPECT_EQ(std::stod(v["max_displacement"]), 0.0);  // material coordinates are the placed rest shape
      EXPECT_EQ(v["log_fragments"], "1");
    } else {
      EXPECT_GT(std::stod(v["max_displacement"]), 1e-3);  // flung at 6 m/s for 2 ms: millimetres
      EXPECT_GT(std::stoi(v["log_fragments"]), 1);
      EXPECT_GT(std::stod(v["max_separation"]), 0.0);  // the slab is in tension at the clamp
    }
  }
}

// meshio reads the .vtu with the same fields, the OBJ with one group per body and label
// (group 0 outer, 1 fracture for the one body) holding as many faces as the PLY gives
// each label, and frames.pvd lists every frame at k / frame_rate.
TEST(MeshReaders, MeshioReadsVtuObjAndThePvdSeries) {
  const auto python = test::pythonWith("meshio");
  if (!python) GTEST_SKIP() << "meshio is not installed (apt-get install python3-meshio): VTU and OBJ not checked";
  const fs::path& dir = tearRun();
  const auto r = test::runPython(*python, std::string(kRunLogFacts) + R"(
import meshio, numpy as np, os, xml.etree.ElementTree as ET
d, k = sys.argv[1], int(sys.argv[2])
m = meshio.read(d + "/frame_%05d.vtu" % k)
print("vtu_tetra=%d" % sum(len(c.data) for c in m.cells if c.type == "tetra"))
print("vtu_fields=" + ",".join(sorted(list(m.point_data) + list(m.cell_data))))
p = meshio.read(d + "/frame_%05d.ply" % k)
lab = np.concatenate(p.cell_data["fracture"])
print("ply_outer=%d" % (lab == 0).sum()); print("ply_fracture=%d" % (lab == 1).sum())
o = meshio.read(d + "/frame_%05d.obj" % k)
ids = np.concatenate([np.asarray(g) for g in o.cell_data["obj:group_ids"]])
print("obj_group0=%d" % (ids == 0).sum()); print("obj_group1=%d" % (ids == 1).sum())
print("obj_points=%d" % len(o.points)); print("ply_points=%d" % len(p.points))
print("same_points=%d" % int(np.array_equal(o.points.astype(np.float32), p.points.astype(np.float32))))
sets = ET.parse(d + "/frames.pvd").getroot().find("Collection").findall("DataSet")
print("pvd=" + " ".join("%s@%s:%d" % (s.get("file"), s.get("timestep"), os.path.exists(d + "/" + s.get("file"))) for s in sets))
)",
                                 {dir.string(), "1"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto v = keyValues(r.output);
  EXPECT_EQ(v["vtu_tetra"], v["log_elements"]);
  EXPECT_EQ(v["vtu_fields"], "body,displacement,fragment,separation_over_threshold,stress,velocity");
  EXPECT_GT(std::stoi(v["ply_fracture"]), 0);  // frame 1 has crack surface
  EXPECT_EQ(v["obj_group0"], v["ply_outer"]);
  EXPECT_EQ(v["obj_group1"], v["ply_fracture"]);
  EXPECT_EQ(v["obj_points"], v["ply_points"]);
  EXPECT_EQ(v["same_points"], "1");  // both shortest round-trip text of the same floats
  EXPECT_EQ(v["pvd"], "frame_00000.vtu@0:1 frame_00001.vtu@0.002:1 frame_00002.vtu@0.004:1");
}
