#include "sim/surface.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "sim/face_key.hpp"

namespace fracture::sim {

namespace {

// The elements on either side of every face (-1: none).
using FaceSides = std::unordered_map<FaceKey, std::array<int32_t, 2>, FaceKeyHash>;

FaceSides faceSides(const TetMesh& mesh) {
  FaceSides sides;
  sides.reserve(mesh.elementCount() * 3);
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f) {
      auto [it, fresh] = sides.try_emplace(faceKey(mesh.elements[e], f), std::array<int32_t, 2>{int32_t(e), -1});
      if (!fresh) it->second[1] = int32_t(e);
    }
  return sides;
}

int localIndex(const Tet& t, int32_t node) { return int(std::find(t.begin(), t.end(), node) - t.begin()); }

// Union-find over face corners (face * 3 + k); the smaller index is the root, so the
// classes come out the same on every run.
struct Corners {
  std::vector<int32_t> parent;
  int32_t find(int32_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  }
  void join(int32_t a, int32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

std::vector<BoundaryFace> boundaryFaces(const TetMesh& mesh) {
  const FaceSides sides = faceSides(mesh);
  std::vector<BoundaryFace> out;
  for (std::size_t e = 0; e < mesh.elementCount(); ++e)
    for (int f = 0; f < 4; ++f)
      if (sides.at(faceKey(mesh.elements[e], f))[1] < 0) {
        const Tet& t = mesh.elements[e];
        const bool original = e < mesh.originalFaces.size() && (mesh.originalFaces[e] >> f) & 1u;
        out.push_back({{t[kTetFaces[f][0]], t[kTetFaces[f][1]], t[kTetFaces[f][2]]}, int32_t(e), !original, int8_t(f)});
      }
  return out;
}

namespace {

// Joins the corners of boundary faces that meet along an edge of the manifold surface.
class EdgeJoiner {
public:
  EdgeJoiner(const TetMesh& mesh, const std::vector<BoundaryFace>& faces)
      : mesh_(mesh), faces_(faces), sides_(faceSides(mesh)), corners_{std::vector<int32_t>(faces.size() * 3)} {
    faceAt_.reserve(faces.size());
    for (std::size_t i = 0; i < faces.size(); ++i) faceAt_[int64_t(faces[i].element) * 4 + faces[i].local] = int32_t(i);
    std::iota(corners_.parent.begin(), corners_.parent.end(), 0);
  }

  // The boundary faces `at` edge ab (a < b). Two: they are the two sides of a manifold
  // edge. More: wedges of solid meet at the edge only; each wedge's faces are a start
  // (going a to b) and an end, found across the solid. Seen along a -> b, the solid of a
  // wedge lies clockwise of its start face (the outward normal points anticlockwise), so
  // the empty space after its end face leads to the start of the wedge next clockwise:
  // the two faces of that gap are joined, as if the wedges were pulled apart at the edge.
  void joinAt(int32_t a, int32_t b, const std::vector<int32_t>& at) {
    if (at.size() == 2) return join(at[0], at[1], a, b);
    struct Wedge {
      int32_t start, end;
      double angle;  // of the start face's third node about the edge
    };
    const Vec3 xa = mesh_.world[a], axis = (mesh_.world[b] - xa).normalized();
    const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    std::vector<Wedge> wedges;
    for (const int32_t f : at) {
      const auto& n = faces_[f].nodes;
      const int ka = int(std::find(n.begin(), n.end(), a) - n.begin());
      if (n[(ka + 1) % 3] != b) continue;  // an end face
      const Vec3 c = mesh_.world[n[(ka + 2) % 3]] - xa;
      wedges.push_back({f, acrossSolid(f, a, b), std::atan2(c.dot(e2), c.dot(e1))});
    }
    std::sort(wedges.begin(), wedges.end(), [](const Wedge& p, const Wedge& q) { return p.angle < q.angle; });
    for (std::size_t w = 0; w < wedges.size(); ++w)
      join(wedges[w].end, wedges[(w + wedges.size() - 1) % wedges.size()].start, a, b);
  }

  Corners& corners() { return corners_; }

private:
  // Walks around edge ab from boundary face `from` into its element and on through the
  // faces that hold ab until the walk leaves the solid: the face there bounds the same
  // wedge of solid.
  int32_t acrossSolid(int32_t from, int32_t a, int32_t b) const {
    int32_t e = faces_[from].element;
    int entered = faces_[from].local;
    for (std::size_t guard = 0; guard <= mesh_.elementCount(); ++guard) {
      const Tet& t = mesh_.elements[e];
      const int la = localIndex(t, a), lb = localIndex(t, b);
      int other = -1;  // the faces of t holding ab are those opposite its other two corners
      for (int l = 0; l < 4; ++l)
        if (l != la && l != lb && l != entered) other = l;
      const FaceKey key = faceKey(t, other);
      const auto& side = sides_.at(key);
      const int32_t next = side[0] == e ? side[1] : side[0];
      if (next < 0) return faceAt_.at(int64_t(e) * 4 + other);
      entered = 0;
      while (faceKey(mesh_.elements[next], entered) != key) ++entered;
      e = next;
    }
    return from;  // not reached on a valid mesh
  }
  int32_t corner(int32_t face, int32_t node) const {
    const auto& n = faces_[face].nodes;
    return face * 3 + int32_t(std::find(n.begin(), n.end(), node) - n.begin());
  }
  void join(int32_t f, int32_t g, int32_t a, int32_t b) {
    corners_.join(corner(f, a), corner(g, a));
    corners_.join(corner(f, b), corner(g, b));
  }

  const TetMesh& mesh_;
  const std::vector<BoundaryFace>& faces_;
  FaceSides sides_;
  std::unordered_map<int64_t, int32_t> faceAt_;  // element * 4 + local face -> boundary face
  Corners corners_;
};

// A surface vertex per class of joined corners, numbered in order of first use.
void numberVertices(Corners& corners, ManifoldSurface& s) {
  std::vector<int32_t> vertexOf(corners.parent.size(), -1);
  s.corners.resize(s.faces.size());
  for (int32_t i = 0; i < int32_t(s.faces.size()); ++i)
    for (int k = 0; k < 3; ++k) {
      int32_t& v = vertexOf[corners.find(i * 3 + k)];
      if (v < 0) {
        v = int32_t(s.vertexNode.size());
        s.vertexNode.push_back(s.faces[i].nodes[k]);
      }
      s.corners[i][k] = v;
    }
}

}  // namespace

ManifoldSurface manifoldSurface(const TetMesh& mesh) {
  ManifoldSurface s;
  s.faces = boundaryFaces(mesh);
  // The boundary faces at every edge (a < b), joined edge by edge in a fixed order so
  // the vertices come out the same on every run.
  std::unordered_map<int64_t, std::vector<int32_t>> atEdge;
  atEdge.reserve(s.faces.size() * 2);
  auto edgeKey = [](int32_t a, int32_t b) { return int64_t(std::min(a, b)) << 32 | uint32_t(std::max(a, b)); };
  for (int32_t i = 0; i < int32_t(s.faces.size()); ++i)
    for (int k = 0; k < 3; ++k) atEdge[edgeKey(s.faces[i].nodes[k], s.faces[i].nodes[(k + 1) % 3])].push_back(i);
  std::vector<int64_t> keys;
  keys.reserve(atEdge.size());
  for (const auto& [key, faces] : atEdge) keys.push_back(key);
  std::sort(keys.begin(), keys.end());
  EdgeJoiner joiner(mesh, s.faces);
  for (const int64_t key : keys) joiner.joinAt(int32_t(key >> 32), int32_t(key & 0xffffffff), atEdge[key]);
  numberVertices(joiner.corners(), s);
  return s;
}

}  // namespace fracture::sim
