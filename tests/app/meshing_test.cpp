// Shapes meshed by gmsh and tetrahedral files read by hand: volumes against the
// analytic ones, and the readers against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/mesh_io/meshing.hpp"
#include "app/mesh_io/tet_file.hpp"
#include "sim/error.hpp"

using namespace fracture;
using app::Shape;

namespace {

double volume(const app::RawTetMesh& m) {
  double v = 0;
  for (const auto& t : m.elements) v += sim::signedVolume(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]], m.nodes[t[3]]);
  return v;
}

Shape primitive(Shape::Type type) {
  Shape s;
  s.type = type;
  s.where = "test";
  return s;
}

}  // namespace

TEST(Meshing, BoxVolumeIsExact) {
  Shape s = primitive(Shape::Type::Box);
  s.size = sim::Vec3(0.2, 0.1, 0.05);
  // Planar faces are meshed exactly: the volume is exact up to rounding.
  EXPECT_NEAR(volume(app::meshShape(s, 0.02)), 0.2 * 0.1 * 0.05, 1e-12);
}

TEST(Meshing, CurvedShapesApproachTheirVolume) {
  // A polyhedral mesh of a curved surface with chord h / R = 0.1 loses about
  // (h / R)^2 / 8 ~ 0.1% ... 1% of the volume per curved face; 3% bounds it.
  Shape sphere = primitive(Shape::Type::Sphere);
  sphere.radius = 0.1;
  EXPECT_NEAR(volume(app::meshShape(sphere, 0.01)), 4.0 / 3 * M_PI * 1e-3, 0.03 * 4.0 / 3 * M_PI * 1e-3);
  Shape bowl = primitive(Shape::Type::Bowl);
  bowl.radius = 0.1;
  bowl.thickness = 0.02;
  const double bowlVolume = 2.0 / 3 * M_PI * (std::pow(0.1, 3) - std::pow(0.08, 3));
  EXPECT_NEAR(volume(app::meshShape(bowl, 0.01)), bowlVolume, 0.03 * bowlVolume);
}

TEST(Meshing, CsgDifferenceRemovesTheTool) {
  Shape box = primitive(Shape::Type::Box);
  box.size = sim::Vec3(0.2, 0.2, 0.2);
  Shape hole = primitive(Shape::Type::Cylinder);
  hole.radius = 0.05;
  hole.height = 0.4;
  Shape diff = primitive(Shape::Type::Difference);
  diff.children = {box, hole};
  const double expected = 0.008 - M_PI * 0.05 * 0.05 * 0.2;
  EXPECT_NEAR(volume(app::meshShape(diff, 0.02)), expected, 0.03 * expected);
}

// Elements with nodes on both sides of the plane x = x0 by more than 1e-9 m (rounding of
// gmsh's coordinates, far below any element).
int straddling(const app::RawTetMesh& m, double x0) {
  int count = 0;
  for (const auto& t : m.elements) {
    bool below = false, above = false;
    for (int32_t n : t) {
      below = below || m.nodes[n].x() < x0 - 1e-9;
      above = above || m.nodes[n].x() > x0 + 1e-9;
    }
    count += below && above;
  }
  return count;
}

// A union whose operands name materials is meshed conforming to the faces between them
// (gmsh's fragments), so no element straddles two materials; of one material it is fused
// as before, and elements cross where the operands met. Two boxes meeting at x = 0.03, off
// the 0.04 m element grid on purpose.
TEST(Meshing, AUnionOfMaterialsConformsToTheFacesBetweenItsOperands) {
  Shape left = primitive(Shape::Type::Box), right = primitive(Shape::Type::Box);
  left.size = sim::Vec3(0.13, 0.1, 0.1);
  left.placement.position = sim::Vec3(-0.035, 0, 0);  // x from -0.1 to 0.03
  right.size = sim::Vec3(0.07, 0.1, 0.1);
  right.placement.position = sim::Vec3(0.065, 0, 0);  // x from 0.03 to 0.1
  Shape fused = primitive(Shape::Type::Union);
  fused.children = {left, right};
  Shape mixed = fused;
  mixed.children[1].material = "glue";
  const app::RawTetMesh one = app::meshShape(fused, 0.04), two = app::meshShape(mixed, 0.04);
  EXPECT_GT(straddling(one, 0.03), 0);  // fused: the interface is not in the model
  EXPECT_EQ(straddling(two, 0.03), 0);
  // Planar faces: both volumes exact up to rounding, the pieces neither lost nor doubled.
  EXPECT_NEAR(volume(one), 0.2 * 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(volume(two), 0.2 * 0.1 * 0.1, 1e-12);
  // Overlapping operands: the overlap is a piece of its own, counted once.
  Shape overlap = mixed;
  overlap.children[1].size = sim::Vec3(0.11, 0.1, 0.1);
  overlap.children[1].placement.position = sim::Vec3(0.045, 0, 0);  // x from -0.01 to 0.1
  const app::RawTetMesh three = app::meshShape(overlap, 0.04);
  EXPECT_NEAR(volume(three), 0.2 * 0.1 * 0.1, 1e-12);
  EXPECT_EQ(straddling(three, -0.01), 0);
  EXPECT_EQ(straddling(three, 0.03), 0);
}

TEST(Meshing, ClosedObjSurfaceIsTetrahedralized) {
  const auto dir = std::filesystem::temp_directory_path() / ("fracture_mesh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A unit cube, faces counter-clockwise seen from outside.
  std::ofstream(dir / "cube.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  Shape s = primitive(Shape::Type::SurfaceFile);
  s.path = (dir / "cube.obj").string();
  s.scale = 0.1;
  EXPECT_NEAR(volume(app::meshShape(s, 0.03)), 1e-3, 1e-12);
}

TEST(TetFile, GmshAndTetGenReadTheSameTetrahedron) {
  const auto dir = std::filesystem::temp_directory_path() / ("fracture_tetfile_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "t.msh") << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 0 1\n1 0 0 0 1 1 1 0 0\n$EndEntities\n"
                                  "$Nodes\n1 4 10 13\n3 1 0 4\n10\n11\n12\n13\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n"
                                  "$Elements\n1 1 1 1\n3 1 4 1\n7 10 11 12 13\n$EndElements\n";
  std::ofstream(dir / "t.node") << "# a tet\n4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n";
  std::ofstream(dir / "t.ele") << "1 4 0\n0 0 1 3 2\n";
  app::RawTetMesh a = app::readTetFile((dir / "t.msh").string(), 2.0);
  app::RawTetMesh b = app::readTetFile((dir / "t.ele").string(), 2.0);
  app::validateTetMesh(a, "a");
  app::validateTetMesh(b, "b");  // TetGen's order is negatively oriented: flipped
  EXPECT_NEAR(volume(a), 8.0 / 6, 1e-15);
  EXPECT_NEAR(volume(b), 8.0 / 6, 1e-15);
}

TEST(TetFile, HugeCountIsRejectedBeforeAllocating) {
  const auto dir = std::filesystem::temp_directory_path() / ("fracture_tetfile_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "huge.node") << "4000000000000 3 0 0\n1 0 0 0\n";
  std::ofstream(dir / "huge.ele") << "1 4 0\n1 1 1 1 1\n";  // both files are read before either is parsed
  try {
    app::readTetFile((dir / "huge.node").string(), 1.0);
    FAIL() << "a count larger than the file must be rejected";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("huge.node:1: expected the number of points"), std::string::npos) << e.what();
  }
}

// Issue 22 items 1-3: the element count is estimated before gmsh meshes (a 1 m box at
// mesh_size 1e-4 passed 2.45 GB and kept growing). The estimate, kElementsPerCell x
// volume / mesh_size^3, must be a lower bound of what gmsh makes (so it refuses only
// meshes surely over budget) and within a factor 2.5 of it (measured 4.5 to 9.0 per
// cell, the worst on the thinnest shape, so 2 plus margin).
TEST(Meshing, ElementEstimateIsALowerBoundWithinAFactorOfTwoAndAHalf) {
  Shape box = primitive(Shape::Type::Box);
  box.size = sim::Vec3(0.2, 0.2, 0.2);
  Shape ball = primitive(Shape::Type::Sphere);
  ball.radius = 0.1;
  Shape slab = primitive(Shape::Type::Box);
  slab.size = sim::Vec3(0.3, 0.3, 0.03);
  for (const auto& [shape, h] : {std::pair{box, 0.02}, std::pair{ball, 0.02}, std::pair{slab, 0.03}}) {
    const app::RawTetMesh m = app::meshShape(shape, h);
    const double estimate = app::kElementsPerCell * volume(m) / (h * h * h);
    const double count = static_cast<double>(m.elements.size());
    EXPECT_LE(estimate, count) << "radius " << shape.radius;
    EXPECT_GE(estimate, count / 2.5) << "radius " << shape.radius;
  }
}

TEST(Meshing, AMeshOverTheBudgetIsRefusedBeforeMeshingNamingBodyAndBudget) {
  Shape box = primitive(Shape::Type::Box);
  box.size = sim::Vec3(1, 1, 1);
  app::MeshBudget budget;
  budget.body = "rock";
  try {
    app::meshShape(box, 1e-4, budget);  // 4.5e12 elements: terabytes
    FAIL() << "the default budget must refuse 4.5e12 elements";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    const std::string m = e.what();
    EXPECT_NE(m.find("test: body 'rock': mesh_size 0.0001 m on its volume of 1 m^3 makes about 4.5e+12 elements"),
              std::string::npos) << m;
    EXPECT_NE(m.find("over the default budget (no limits.max_elements given) of 2000000 elements"), std::string::npos)
        << m;
    // The size that fits: (4.5 / 2e6)^(1/3) = 0.0131 m.
    EXPECT_NE(m.find("give a mesh_size of at least 0.0131037 m"), std::string::npos) << m;
  }
  budget.maxElements = 100;  // limits.max_elements: 100; the box at 0.2 m would make ~560
  budget.limitName = "limits.max_elements";
  EXPECT_THROW(app::meshShape(box, 0.2, budget), Error);
  budget.maxElements = 100000;
  EXPECT_GT(app::meshShape(box, 0.2, budget).elements.size(), 100u);
}

// An exception from OpenCASCADE (a box below its tolerance) names the body.
TEST(Meshing, AGmshFailureNamesTheBody) {
  Shape tiny = primitive(Shape::Type::Box);
  tiny.size = sim::Vec3(1e-8, 1e-8, 1e-8);
  app::MeshBudget budget;
  budget.body = "dust";
  try {
    app::meshShape(tiny, 1e-9, budget);
    FAIL() << "a 1e-8 m box is expected to fail in gmsh";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("test: body 'dust': gmsh could not mesh this shape"), std::string::npos)
        << e.what();
  }
}
