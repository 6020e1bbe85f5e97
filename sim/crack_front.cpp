#include "sim/crack_front.hpp"

namespace fracture::sim {

namespace {
bool hasNode(const Tet& t, int32_t v) { return t[0] == v || t[1] == v || t[2] == v || t[3] == v; }
}  // namespace

bool isFractureFace(const TetMesh& mesh, int32_t element, int face) {
  if ((mesh.originalFaces[element] >> face) & 1u) return false;
  const Tet& t = mesh.elements[element];
  const int32_t a = t[kTetFaces[face][0]], b = t[kTetFaces[face][1]], c = t[kTetFaces[face][2]];
  for (int32_t k = mesh.incidenceStart[a]; k < mesh.incidenceStart[a + 1]; ++k) {
    const int32_t other = mesh.incidence[k] / 4;
    if (other != element && hasNode(mesh.elements[other], b) && hasNode(mesh.elements[other], c)) return false;
  }
  return true;
}

bool onCrackFront(const TetMesh& mesh, int32_t node) {
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k) {
    const int32_t e = mesh.incidence[k] / 4;
    for (int f = 0; f < 4; ++f)
      if (isFractureFace(mesh, e, f)) return true;
  }
  return false;
}

bool hasCrack(const TetMesh& mesh) {
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f)
      if (isFractureFace(mesh, static_cast<int32_t>(e), f)) return true;
  return false;
}

bool hasFractureFace(const TetMesh& mesh, std::span<const int32_t> elements) {
  for (int32_t e : elements)
    for (int f = 0; f < 4; ++f)
      if (isFractureFace(mesh, e, f)) return true;
  return false;
}

}  // namespace fracture::sim
