#include "app/run/vtu_writer.hpp"

#include <charconv>

#include "app/run/text_number.hpp"
#include <cmath>
#include <cstdio>

#include "sim/fracture_threshold.hpp"
#include "sim/fragments.hpp"
#include "sim/separation_tensor.hpp"

namespace fracture::app {

namespace {

void open(std::string& out, const char* type, const char* name, int components) {
  out += "<DataArray type=\"";
  out += type;
  out += "\" Name=\"";
  out += name;
  out += "\" NumberOfComponents=\"" + std::to_string(components) + "\" format=\"ascii\">\n";
}
void close(std::string& out) { out += "\n</DataArray>\n"; }

// v+ / tau_n at every node of a body (0 where it cannot break).
std::vector<double> separationRatio(const sim::Body& body) {
  const sim::TetMesh& mesh = body.mesh;
  std::vector<double> ratio(mesh.nodeCount(), 0.0);
  if (!body.materials().anyBreakable() || mesh.elementCount() == 0) return ratio;
  sim::SeparationScratch scratch;
  std::vector<sim::Mat3> zeta;
  sim::separationTensors(mesh, body.materials(), scratch, zeta);
  for (std::size_t n = 0; n < mesh.nodeCount(); ++n) {
    const double tau = sim::nodeThreshold(mesh, body.materials(), int32_t(n));
    if (std::isfinite(tau) && tau > 0) ratio[n] = sim::largestEigenpair(zeta[n]).value / tau;
  }
  return ratio;
}

}  // namespace

std::string vtuBytes(const sim::World& world) {
  std::size_t nodes = 0, elements = 0;
  for (const sim::Body& b : world.bodies) {
    nodes += b.mesh.nodeCount();
    elements += b.mesh.elementCount();
  }
  std::string out =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"" +
      std::to_string(nodes) + "\" NumberOfCells=\"" + std::to_string(elements) + "\">\n";
  out.reserve(out.size() + nodes * 200 + elements * 260);

  out += "<PointData Vectors=\"velocity\" Scalars=\"separation_over_threshold\">\n";
  open(out, "Float64", "velocity", 3);
  for (const sim::Body& b : world.bodies)
    for (const sim::Vec3& v : b.mesh.velocity)
      for (int k = 0; k < 3; ++k) appendNumber(out, v[k]);
  close(out);
  open(out, "Float64", "displacement", 3);
  for (const sim::Body& b : world.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n)
      for (int k = 0; k < 3; ++k) appendNumber(out, b.mesh.world[n][k] - b.mesh.material[n][k]);
  close(out);
  open(out, "Float64", "separation_over_threshold", 1);
  for (const sim::Body& b : world.bodies)
    for (double r : separationRatio(b)) appendNumber(out, r);
  close(out);
  out += "</PointData>\n<CellData Tensors=\"stress\" Scalars=\"fragment\">\n";

  open(out, "Float64", "stress", 9);
  for (const sim::Body& b : world.bodies)
    for (std::size_t e = 0; e < b.mesh.elementCount(); ++e) {
      const sim::Mat3 s = sim::paperStress(b.mesh, b.materials(), e);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) appendNumber(out, s(i, j));
    }
  close(out);
  open(out, "Int32", "fragment", 1);
  int32_t firstFragment = 0;
  for (const sim::Body& b : world.bodies) {
    std::vector<int32_t> piece;
    const std::size_t count = sim::fragments(b.mesh, &piece).size();
    for (int32_t p : piece) appendNumber(out, firstFragment + p);
    firstFragment += int32_t(count);
  }
  close(out);
  open(out, "Int32", "body", 1);
  for (std::size_t i = 0; i < world.bodies.size(); ++i)
    for (std::size_t e = 0; e < world.bodies[i].mesh.elementCount(); ++e) appendNumber(out, int32_t(i));
  close(out);
  out += "</CellData>\n<Points>\n";

  open(out, "Float64", "Points", 3);
  for (const sim::Body& b : world.bodies)
    for (const sim::Vec3& x : b.mesh.world)
      for (int k = 0; k < 3; ++k) appendNumber(out, x[k]);
  close(out);
  out += "</Points>\n<Cells>\n";
  open(out, "Int64", "connectivity", 1);
  int64_t base = 0;
  for (const sim::Body& b : world.bodies) {
    for (const sim::Tet& t : b.mesh.elements)
      for (int32_t n : t) appendNumber(out, base + n);
    base += int64_t(b.mesh.nodeCount());
  }
  close(out);
  open(out, "Int64", "offsets", 1);
  for (std::size_t e = 1; e <= elements; ++e) appendNumber(out, int64_t(4 * e));
  close(out);
  open(out, "UInt8", "types", 1);
  for (std::size_t e = 0; e < elements; ++e) out += "10 ";  // VTK_TETRA
  close(out);
  out += "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  return out;
}

std::string pvdBytes(int lastFrame, double frameRate) {
  std::string out = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (int k = 0; k <= lastFrame; ++k) {
    char time[32], file[32];
    *std::to_chars(time, time + sizeof time - 1, k / frameRate).ptr = '\0';
    std::snprintf(file, sizeof file, "frame_%05d.vtu", k);
    out += std::string("<DataSet timestep=\"") + time + "\" part=\"0\" file=\"" + file + "\"/>\n";
  }
  return out + "</Collection>\n</VTKFile>\n";
}

}  // namespace fracture::app
