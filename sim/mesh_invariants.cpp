#include "sim/mesh_invariants.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace fracture::sim {

namespace {

struct FaceKeyHash {
  std::size_t operator()(const std::array<int32_t, 3>& k) const {
    std::size_t h = 1469598103934665603ull;
    for (int32_t v : k) h = (h ^ static_cast<uint32_t>(v)) * 1099511628211ull;
    return h;
  }
};

// Parity of the permutation sorting a face's three nodes: faces seen from the two
// elements sharing them must have opposite windings.
int windingParity(std::array<int32_t, 3> f) {
  int swaps = 0;
  if (f[0] > f[1]) std::swap(f[0], f[1]), ++swaps;
  if (f[1] > f[2]) std::swap(f[1], f[2]), ++swaps;
  if (f[0] > f[1]) std::swap(f[0], f[1]), ++swaps;
  return swaps & 1;
}

bool closeRelative(double a, double b, double tol) { return std::abs(a - b) <= tol * std::max(std::abs(b), 1e-300); }

}  // namespace

MeshReference referenceOf(const TetMesh& mesh, double density) {
  MeshReference r;
  r.totalVolume = mesh.totalVolume();
  Material only;
  only.density = density;
  r.totalMass = mesh.totalMass() - mesh.addedMass(only);  // the physical mass
  r.density = density;
  return r;
}

MeshReference referenceOf(const TetMesh& mesh, const Materials& materials) {
  MeshReference r;
  r.totalVolume = mesh.totalVolume();
  r.totalMass = mesh.totalMass() - mesh.addedMass(materials);
  r.density = materials[0].density;
  for (std::size_t i = 0; i < materials.size() && !materials.single(); ++i) r.densities.push_back(materials[i].density);
  return r;
}

std::vector<std::string> checkMeshInvariants(const TetMesh& mesh, const MeshReference& ref) {
  std::vector<std::string> out;
  const std::size_t limit = 20;  // per kind: enough to diagnose, short enough to print
  auto report = [&](int& count, const std::string& what) {
    if (count++ < static_cast<int>(limit)) out.push_back(what);
  };
  const std::size_t nn = mesh.nodeCount(), ne = mesh.elementCount();
  if (mesh.world.size() != nn || mesh.velocity.size() != nn || mesh.mass.size() != nn || mesh.fixed.size() != nn)
    out.push_back("per-node arrays differ in size");
  if (mesh.beta.size() != ne || mesh.volume.size() != ne || mesh.omegaSqBound.size() != ne ||
      mesh.originalFaces.size() != ne || (!mesh.massScale.empty() && mesh.massScale.size() != ne) ||
      (!mesh.materialIndex.empty() && mesh.materialIndex.size() != ne))
    out.push_back("per-element arrays differ in size");
  if (!out.empty()) return out;

  int bad = 0;
  for (std::size_t n = 0; n < nn; ++n)
    if (!mesh.material[n].allFinite() || !mesh.world[n].allFinite() || !mesh.velocity[n].allFinite())
      report(bad, "node " + std::to_string(n) + " has a non-finite position or velocity");

  int badElement = 0;
  bool outOfRange = false;
  std::vector<uint8_t> referenced(nn, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    const Tet& t = mesh.elements[e];
    bool inRange = true;
    for (int32_t v : t) inRange = inRange && v >= 0 && static_cast<std::size_t>(v) < nn;
    if (!inRange) {
      outOfRange = true;
      report(badElement, "element " + std::to_string(e) + " refers to a node out of range");
      continue;
    }
    for (int32_t v : t) referenced[v] = 1;
    const double v = signedVolume(mesh.material[t[0]], mesh.material[t[1]], mesh.material[t[2]], mesh.material[t[3]]);
    std::ostringstream s;
    if (!(v > ref.volumeFloor)) {
      s << "element " << e << " has material volume " << v << " m^3, not above the floor " << ref.volumeFloor;
      report(badElement, s.str());
    } else if (!closeRelative(mesh.volume[e], v, 1e-9)) {
      s << "element " << e << " caches volume " << mesh.volume[e] << " but its corners give " << v;
      report(badElement, s.str());
    }
  }
  if (outOfRange) return out;  // the face and incidence checks need valid indices

  if (ref.totalVolume > 0 && !closeRelative(mesh.totalVolume(), ref.totalVolume, ref.relativeTolerance)) {
    std::ostringstream s;
    s.precision(17);
    s << "total volume " << mesh.totalVolume() << " m^3 differs from the reference " << ref.totalVolume;
    out.push_back(s.str());
  }
  // Mass scaling adds mass on purpose (sim/mass_scaling.hpp): compare the physical mass.
  double added = 0;
  for (std::size_t e = 0; e < mesh.massScale.size(); ++e)
    added += (mesh.massScale[e] - 1.0) * ref.densityOf(mesh, e) * mesh.volume[e];
  const double physicalMass = mesh.totalMass() - added;
  if (ref.totalMass > 0 && !closeRelative(physicalMass, ref.totalMass, ref.relativeTolerance)) {
    std::ostringstream s;
    s.precision(17);
    s << "total mass " << physicalMass << " kg (without the added mass) differs from the reference " << ref.totalMass;
    out.push_back(s.str());
  }

  int unreferenced = 0;
  for (std::size_t n = 0; n < nn; ++n)
    if (!referenced[n]) report(unreferenced, "node " + std::to_string(n) + " belongs to no element");

  // Faces: count and winding of each; interior faces must not carry the original bit.
  struct FaceUse {
    int count = 0;
    int parity = 0;
    bool original = false;
  };
  std::unordered_map<std::array<int32_t, 3>, FaceUse, FaceKeyHash> faces;
  faces.reserve(ne * 4);
  for (std::size_t e = 0; e < ne; ++e)
    for (int f = 0; f < 4; ++f) {
      const Tet& t = mesh.elements[e];
      const std::array<int32_t, 3> face = {t[kTetFaces[f][0]], t[kTetFaces[f][1]], t[kTetFaces[f][2]]};
      std::array<int32_t, 3> key = face;
      std::sort(key.begin(), key.end());
      FaceUse& u = faces[key];
      ++u.count;
      u.parity += windingParity(face);
      u.original = u.original || ((mesh.originalFaces[e] >> f) & 1u);
    }
  int badFace = 0;
  for (const auto& [key, u] : faces) {
    const std::string name = "face (" + std::to_string(key[0]) + ", " + std::to_string(key[1]) + ", " +
                             std::to_string(key[2]) + ")";
    if (u.count > 2) report(badFace, name + " is shared by " + std::to_string(u.count) + " elements");
    if (u.count == 2 && u.parity != 1) report(badFace, name + " is seen with the same winding by both its elements");
    if (u.count == 2 && u.original) report(badFace, name + " is interior but flagged as original surface");
  }

  if (ref.density > 0) {
    int badMass = 0;
    std::vector<double> expect(nn, 0.0);
    for (std::size_t e = 0; e < ne; ++e)
      for (int32_t v : mesh.elements[e]) expect[v] += ref.densityOf(mesh, e) * mesh.volume[e] * mesh.elementMassScale(e) / 4.0;
    for (std::size_t n = 0; n < nn; ++n)
      if (!closeRelative(mesh.mass[n], expect[n], ref.relativeTolerance)) {
        std::ostringstream s;
        s << "node " << n << " has mass " << mesh.mass[n] << " kg, its elements give " << expect[n];
        report(badMass, s.str());
      }
  }

  TetMesh copy;
  copy.material = mesh.material;
  copy.elements = mesh.elements;
  copy.buildIncidence();
  if (copy.incidenceStart != mesh.incidenceStart || copy.incidence != mesh.incidence)
    out.push_back("incidence differs from a rebuild (call buildIncidence after topology changes)");
  return out;
}

}  // namespace fracture::sim
