// .msh files of every version and encoding gmsh writes (app/mesh_io/gmsh_msh_file.hpp,
// dispatched by app/mesh_io/tet_file.cpp): the same mesh read from each, then the same
// validation; other volume elements and a mesh_size on a mesh body are refused.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/mesh_io/meshing.hpp"
#include "app/mesh_io/tet_file.hpp"
#include "sim/error.hpp"
#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using namespace fracture;

namespace {

double volume(const app::RawTetMesh& m) {
  double v = 0;
  for (const auto& t : m.elements) v += sim::signedVolume(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]);
  return v;
}

fs::path scratch() { return fracture::test::scratchFolder("gmsh_msh"); }

// A 0.1 m box meshed by gmsh, written in format `version`, ASCII or binary; `order` 2
// gives quadratic tetrahedra.
void writeBox(const fs::path& path, double version, bool binary, int order = 1) {
  gmsh::initialize(0, nullptr, false);  // again after another user: gmsh keeps its state
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::clear();
  gmsh::model::add("box");
  gmsh::model::occ::addBox(0, 0, 0, 0.1, 0.1, 0.1);
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.04);
  gmsh::model::mesh::generate(3);
  if (order > 1) gmsh::model::mesh::setOrder(order);
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
  gmsh::write(path.string());
  gmsh::option::setNumber("Mesh.Binary", 0);
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::clear();
}

}  // namespace

TEST(GmshMshFile, EveryVersionAndEncodingReadsTheSameMesh) {
  const fs::path d = scratch();
  struct Variant {
    const char* name;
    double version;
    bool binary;
  };
  const Variant variants[] = {{"a41.msh", 4.1, false}, {"b41.msh", 4.1, true}, {"a22.msh", 2.2, false},
                              {"b22.msh", 2.2, true}};
  for (const Variant& v : variants) writeBox(d / v.name, v.version, v.binary);
  app::RawTetMesh reference = app::readTetFile((d / "a41.msh").string(), 2.0);  // by hand
  app::validateTetMesh(reference, "a41");
  EXPECT_NEAR(volume(reference), 8e-3, 1e-15);  // (0.2 m)^3 after scale 2
  EXPECT_GT(reference.elements.size(), 20u);
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    app::RawTetMesh m = app::readTetFile((d / v.name).string(), 2.0);
    app::validateTetMesh(m, v.name);
    EXPECT_EQ(m.nodes.size(), reference.nodes.size());
    EXPECT_EQ(m.elements.size(), reference.elements.size());
    EXPECT_NEAR(volume(m), 8e-3, 1e-15);
  }
  // A hand-written format 2.2 tetrahedron, as older tools write them.
  std::ofstream(d / "t22.msh") << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n"
                                  "4 0 0 1\n$EndNodes\n$Elements\n1\n1 4 2 0 1 1 2 3 4\n$EndElements\n";
  app::RawTetMesh t = app::readTetFile((d / "t22.msh").string(), 2.0);
  app::validateTetMesh(t, "t22");
  EXPECT_NEAR(volume(t), 8.0 / 6, 1e-15);
  fs::remove_all(d);
}

TEST(GmshMshFile, QuadraticTetrahedraAndMeshSizeOnAMeshBodyAreRefused) {
  const fs::path d = scratch();
  writeBox(d / "q.msh", 2.2, false, 2);
  try {
    app::readTetFile((d / "q.msh").string(), 1.0);
    ADD_FAILURE() << "quadratic tetrahedra were read as linear";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("q.msh: holds volume elements of type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("only linear tetrahedra"), std::string::npos) << e.what();
  }
  writeBox(d / "box.msh", 2.2, true);
  std::ofstream(d / "s.yaml") << "materials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}\nbodies:\n"
                                 "  - shape: {type: mesh, path: box.msh}\n    mesh_size: 0.01\n    material: m\n";
  auto r = test::runFracture({"check", (d / "s.yaml").string()});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("s.yaml:5:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bodies[0].mesh_size is not used for a tetrahedral mesh file"), std::string::npos) << r.output;
  std::ofstream(d / "s.yaml") << "materials:\n  m: {lambda: 1.0e6, mu: 1.0e6, density: 1000}\nbodies:\n"
                                 "  - shape: {type: mesh, path: box.msh}\n    material: m\n";
  r = test::runFracture({"check", (d / "s.yaml").string()});
  EXPECT_EQ(r.exitCode, 0) << r.output;  // the binary 2.2 file itself is fine
  fs::remove_all(d);
}
