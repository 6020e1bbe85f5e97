#include "sim/remesh.hpp"

#include <algorithm>
#include <cmath>

namespace fracture::sim {

namespace {

// A vertex of the failing node's elements, classified against the fracture plane.
struct Vertex {
  int32_t id;
  double distance;  // signed distance to the plane, m (world)
  int side;         // -1, 0 (on the plane or snapped to it), +1
};

// A tetrahedron of the patch being remeshed, before it is written back.
struct PatchTet {
  Tet nodes;
  int32_t parent;
  uint8_t faces;                // originalFaces bits
  double fraction = 1;          // volume / parent volume (product of bisection factors)
  double worstFactor = 1;       // smallest bisection factor in its ancestry
  int32_t snapCandidate = -1;   // the edge endpoint nearest that worst bisection point
  int side = 0;                 // for elements attached to the failing node: -1 or +1
  bool bisected = false;        // its corners' material positions differ from its parent's
};

struct CutEdge {
  int32_t a, b;   // a < b
  double t;       // crossing parameter: p = (1 - t) x_a + t x_b
  bool surface;   // every element around the edge contained the failing node
};

int cornerOf(const Tet& t, int32_t v) {
  for (int c = 0; c < 4; ++c)
    if (t[c] == v) return c;
  return -1;
}

bool contains(const Tet& t, int32_t v) { return cornerOf(t, v) >= 0; }

class Patch {
public:
  Patch(const TetMesh& mesh, int32_t node, const Vec3& normal, const RemeshSettings& settings)
      : mesh_(mesh), node_(node), normal_(normal), settings_(settings), star_(elementsOfNode(mesh, node)) {}

  // Steps 1 and 2 (classification, snapping, bisection) on a local copy.
  void plan() {
    classify();
    for (;;) {
      collectCuts();
      bisectAll();
      if (!(settings_.minVolumeFraction > 0)) return;
      const auto worst = std::min_element(tets_.begin(), tets_.end(),
                                          [](const PatchTet& x, const PatchTet& y) { return x.fraction < y.fraction; });
      if (worst == tets_.end() || worst->fraction >= settings_.minVolumeFraction) return;
      // Snap the endpoint the offending bisection point lies closest to; each pass snaps
      // one more vertex, so this ends.
      vertex(worst->snapCandidate).side = 0;
      ++snapped_;
    }
  }

  // Step 3: hands the node's elements to a side. Returns an empty string on success.
  std::string assignSides() {
    int plus = 0, minus = 0;
    for (PatchTet& t : tets_) {
      if (!contains(t.nodes, node_)) continue;
      bool hasPlus = false, hasMinus = false;
      for (int32_t v : t.nodes) {
        if (v == node_) continue;
        const int s = sideOf(v);
        hasPlus |= s > 0;
        hasMinus |= s < 0;
      }
      if (hasPlus && hasMinus) return "an element of the node still straddles the plane after bisection";
      if (hasPlus || hasMinus) {
        t.side = hasPlus ? 1 : -1;
      } else {  // every other vertex snapped onto the plane: go by the centroid
        Vec3 c = Vec3::Zero();
        for (int32_t v : t.nodes) c += world(v);
        t.side = normal_.dot(c / 4.0 - mesh_.world[node_]) < 0 ? -1 : 1;
      }
      (t.side > 0 ? plus : minus)++;
    }
    if (plus == 0 || minus == 0) return "the plane does not separate the node's elements";
    return {};
  }

  // Checks orientation and size of every produced element (material volumes).
  std::string checkVolumes() const {
    for (const PatchTet& t : tets_) {
      const double v = signedVolume(material(t.nodes[0]), material(t.nodes[1]), material(t.nodes[2]),
                                    material(t.nodes[3]));
      const double floor = settings_.minVolumeFraction * mesh_.volume[t.parent] * (1 - 1e-9);
      if (!(v > 0) || !(v >= floor)) return "a produced element would be inverted or degenerate";
    }
    return {};
  }

  void commit(TetMesh& mesh, const Materials& m, NodeSplit& out) const;

  int bisections() const { return static_cast<int>(cuts_.size()); }
  int snapped() const { return snapped_; }

private:
  Vertex& vertex(int32_t id) {
    return *std::lower_bound(vertices_.begin(), vertices_.end(), id,
                             [](const Vertex& v, int32_t i) { return v.id < i; });
  }
  int sideOf(int32_t id) const {
    if (id == node_ || id >= static_cast<int32_t>(mesh_.nodeCount())) return 0;  // new edge nodes lie on P
    return std::lower_bound(vertices_.begin(), vertices_.end(), id,
                            [](const Vertex& v, int32_t i) { return v.id < i; })
        ->side;
  }
  // Positions of old and tentative new nodes (new node k has id nodeCount + k).
  template <class Get>
  Vec3 interpolated(int32_t id, Get get) const {
    const std::size_t nn = mesh_.nodeCount();
    if (id < static_cast<int32_t>(nn)) return get(id);
    const CutEdge& c = cuts_[id - nn];
    return (1 - c.t) * get(c.a) + c.t * get(c.b);
  }
  Vec3 world(int32_t id) const {
    return interpolated(id, [&](int32_t i) { return mesh_.world[i]; });
  }
  Vec3 material(int32_t id) const {
    return interpolated(id, [&](int32_t i) { return mesh_.material[i]; });
  }

  void classify() {
    const Vec3 x0 = mesh_.world[node_];
    for (int32_t e : star_)
      for (int32_t v : mesh_.elements[e])
        if (v != node_) vertices_.push_back({v, 0.0, 0});
    std::sort(vertices_.begin(), vertices_.end(), [](const Vertex& a, const Vertex& b) { return a.id < b.id; });
    vertices_.erase(std::unique(vertices_.begin(), vertices_.end(),
                                [](const Vertex& a, const Vertex& b) { return a.id == b.id; }),
                    vertices_.end());
    for (Vertex& v : vertices_) {
      const Vec3 r = mesh_.world[v.id] - x0;
      v.distance = normal_.dot(r);
      const double len = r.norm();
      // Angle between the plane and the line from the node to the vertex: asin(|d| / |r|).
      const bool nearPlane = std::abs(v.distance) <= settings_.snapDistance;
      const bool lowAngle = len > 0 && std::asin(std::min(1.0, std::abs(v.distance) / len)) <= settings_.snapAngle;
      v.side = (nearPlane || lowAngle) ? 0 : (v.distance > 0 ? 1 : -1);
      snapped_ += v.side == 0;
    }
  }

  void collectCuts() {
    cuts_.clear();
    for (int32_t e : star_) {
      const Tet& t = mesh_.elements[e];
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
          if (t[i] == node_ || t[j] == node_) continue;
          if (sideOf(t[i]) * sideOf(t[j]) < 0)
            cuts_.push_back({std::min(t[i], t[j]), std::max(t[i], t[j]), 0.0, false});
        }
    }
    std::sort(cuts_.begin(), cuts_.end(), [](const CutEdge& x, const CutEdge& y) {
      return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
    cuts_.erase(std::unique(cuts_.begin(), cuts_.end(),
                            [](const CutEdge& x, const CutEdge& y) { return x.a == y.a && x.b == y.b; }),
                cuts_.end());
    parents_ = star_;
    for (CutEdge& c : cuts_) {
      const double da = vertex(c.a).distance, db = vertex(c.b).distance;
      c.t = da / (da - db);  // strictly inside (0, 1): opposite signs, neither snapped
      c.surface = true;
      for (int32_t e : elementsOfNode(mesh_, c.a)) {
        if (!contains(mesh_.elements[e], c.b)) continue;
        parents_.push_back(e);
        if (!contains(mesh_.elements[e], node_)) c.surface = false;
      }
    }
    std::sort(parents_.begin(), parents_.end());
    parents_.erase(std::unique(parents_.begin(), parents_.end()), parents_.end());
  }

  void bisectAll() {
    tets_.clear();
    for (int32_t e : parents_) tets_.push_back({mesh_.elements[e], e, mesh_.originalFaces[e]});
    const int32_t nn = static_cast<int32_t>(mesh_.nodeCount());
    for (std::size_t k = 0; k < cuts_.size(); ++k) {
      const CutEdge& c = cuts_[k];
      const int32_t p = nn + static_cast<int32_t>(k);
      std::vector<PatchTet> next;
      next.reserve(tets_.size() + 8);
      for (const PatchTet& t : tets_) {
        const int ca = cornerOf(t.nodes, c.a), cb = cornerOf(t.nodes, c.b);
        if (ca < 0 || cb < 0) {
          next.push_back(t);
          continue;
        }
        // Replacing a by p keeps (1 - t) of the volume, replacing b keeps t. The face
        // opposite the kept endpoint is the new interior face; the other faces lie
        // inside the parent's faces and keep their original-surface bits.
        PatchTet keepB = t, keepA = t;
        keepB.nodes[ca] = p;
        keepB.faces &= uint8_t(~(1u << cb));
        keepA.nodes[cb] = p;
        keepA.faces &= uint8_t(~(1u << ca));
        auto scale = [](PatchTet& x, double factor, int32_t nearEnd) {
          x.bisected = true;
          x.fraction *= factor;
          if (factor < x.worstFactor) {
            x.worstFactor = factor;
            x.snapCandidate = nearEnd;
          }
        };
        scale(keepB, 1 - c.t, c.b);
        scale(keepA, c.t, c.a);
        next.push_back(keepB);
        next.push_back(keepA);
      }
      tets_.swap(next);
    }
  }

  const TetMesh& mesh_;
  int32_t node_;
  Vec3 normal_;
  RemeshSettings settings_;
  std::vector<int32_t> star_;
  std::vector<Vertex> vertices_;
  std::vector<CutEdge> cuts_;
  std::vector<int32_t> parents_;
  std::vector<PatchTet> tets_;
  int snapped_ = 0;
};

void Patch::commit(TetMesh& mesh, const Materials& m, NodeSplit& out) const {
  const int32_t nn = static_cast<int32_t>(mesh.nodeCount());
  auto pushNode = [&](Vec3 u, Vec3 x, Vec3 v, uint8_t fixed) {  // by value: push_back may reallocate
    mesh.material.push_back(u);
    mesh.world.push_back(x);
    mesh.velocity.push_back(v);
    mesh.mass.push_back(0.0);
    mesh.fixed.push_back(fixed);
    out.newNodes.push_back(static_cast<int32_t>(mesh.material.size() - 1));
    return out.newNodes.back();
  };
  for (const CutEdge& c : cuts_) {
    auto lerp = [&](const std::vector<Vec3>& q) { return Vec3((1 - c.t) * q[c.a] + c.t * q[c.b]); };
    pushNode(lerp(mesh.material), lerp(mesh.world), lerp(mesh.velocity), mesh.fixed[c.a] && mesh.fixed[c.b]);
  }
  const int32_t minus =
      pushNode(mesh.material[node_], mesh.world[node_], mesh.velocity[node_], mesh.fixed[node_]);
  // Surface twins: a new node on a surface edge used by both sides gets one per side.
  std::vector<int32_t> twin(cuts_.size(), -1);
  for (std::size_t k = 0; k < cuts_.size(); ++k) {
    if (!cuts_[k].surface) continue;
    const int32_t p = nn + static_cast<int32_t>(k);
    bool usedPlus = false, usedMinus = false;
    for (const PatchTet& t : tets_)
      if (contains(t.nodes, p)) (t.side < 0 ? usedMinus : usedPlus) = true;
    if (usedPlus && usedMinus) twin[k] = pushNode(mesh.material[p], mesh.world[p], mesh.velocity[p], mesh.fixed[p]);
  }

  std::vector<int32_t> oldNodes;  // the parents' nodes before the rewrite, for updateIncidence
  for (int32_t e : parents_)
    for (int32_t v : mesh.elements[e]) oldNodes.push_back(v);

  int32_t lastParent = -1;
  for (const PatchTet& pt : tets_) {
    Tet t = pt.nodes;
    if (pt.side < 0)
      for (int32_t& v : t) {
        if (v == node_) v = minus;
        else if (v >= nn && v < nn + static_cast<int32_t>(cuts_.size()) && twin[v - nn] >= 0) v = twin[v - nn];
      }
    int32_t e;
    if (pt.parent != lastParent) {  // the first child takes its parent's slot
      e = pt.parent;
      lastParent = pt.parent;
    } else {
      e = static_cast<int32_t>(mesh.elements.size());
      mesh.elements.push_back(t);
      mesh.beta.emplace_back();
      mesh.volume.push_back(0.0);
      mesh.omegaSqBound.push_back(0.0);
      mesh.originalFaces.push_back(0);
      // The parent's mass scale: the children's scaled masses sum to the parent's.
      if (!mesh.massScale.empty()) mesh.massScale.push_back(mesh.massScale[pt.parent]);
      // And its material: a crack never changes what a piece is made of.
      if (!mesh.materialIndex.empty()) mesh.materialIndex.push_back(mesh.materialIndex[pt.parent]);
    }
    mesh.elements[e] = t;
    mesh.originalFaces[e] = pt.faces;
    // An element only handed to a side keeps its corners' material positions (n- and the
    // twins copy them), so its cached beta, volume and bound stay exact: skip the
    // 12x12 eigen-solve of updateElement() for it.
    if (pt.bisected)
      mesh.updateElementCheaply(e, m);  // exact bounds only where they set the step, below
    else
      mesh.noteElementChanged(e);
    out.touchedElements.push_back(e);
    out.parentElements.push_back(pt.parent);
  }
  // Sort touched elements (and their parents alongside).
  std::vector<std::size_t> order(out.touchedElements.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return out.touchedElements[x] < out.touchedElements[y]; });
  std::vector<int32_t> te, pe;
  for (std::size_t i : order) {
    te.push_back(out.touchedElements[i]);
    pe.push_back(out.parentElements[i]);
  }
  out.touchedElements = std::move(te);
  out.parentElements = std::move(pe);
  mesh.updateIncidence(out.touchedElements, oldNodes);
  mesh.settleOmegaSqBounds(m);

  for (int32_t e : out.touchedElements)
    for (int32_t v : mesh.elements[e]) out.touchedNodes.push_back(v);
  std::sort(out.touchedNodes.begin(), out.touchedNodes.end());
  out.touchedNodes.erase(std::unique(out.touchedNodes.begin(), out.touchedNodes.end()), out.touchedNodes.end());
  for (int32_t v : out.touchedNodes) mesh.mass[v] = mesh.lumpedMass(v, m);
  out.nodePlus = node_;
  out.nodeMinus = minus;
}

}  // namespace

std::vector<int32_t> elementsOfNode(const TetMesh& mesh, int32_t node) {
  std::vector<int32_t> out;
  for (int32_t k = mesh.incidenceStart[node]; k < mesh.incidenceStart[node + 1]; ++k)
    out.push_back(mesh.incidence[k] / 4);
  return out;  // incidence is sorted by element, and a node appears once per element
}

NodeSplit splitNode(TetMesh& mesh, const Materials& material, int32_t node, const Vec3& planeNormal,
                    const RemeshSettings& settings) {
  NodeSplit out;
  const double len = planeNormal.norm();
  if (!(len > 0) || !std::isfinite(len) || !mesh.world[node].allFinite()) {
    out.reason = "the fracture plane or the node position is not finite";
    return out;
  }
  Patch patch(mesh, node, planeNormal / len, settings);
  patch.plan();
  out.bisections = patch.bisections();
  out.snappedVertices = patch.snapped();
  out.reason = patch.assignSides();
  if (out.reason.empty()) out.reason = patch.checkVolumes();
  if (!out.reason.empty()) return out;
  patch.commit(mesh, material, out);
  out.split = true;
  return out;
}

}  // namespace fracture::sim
