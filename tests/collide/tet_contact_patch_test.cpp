// What self contact does around a crack (collide/mesh_proximity.hpp) and how its surface
// and candidate list follow a local mesh change without a rebuild (updateMeshBoundary,
// TetContact::patchAfterMeshChange).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "collide/boundary.hpp"
#include "collide/broad_phase.hpp"
#include "collide/contact_scenes.hpp"
#include "collide/mesh_proximity.hpp"
#include "collide/tet_contact.hpp"
#include "sim/fragments.hpp"

namespace fracture::collide {
namespace {

using sim::Vec3;
using testing::blockBody;

constexpr double kSize = 0.09;  // a 3 x 3 x 3 block of 3 cm cubes

sim::Material breakableMaterial() {
  sim::Material mat = test::testMaterial(1e6, 0.3, 1000);
  mat.toughness = 1e12;  // breakable in principle: self contact on by default
  return mat;
}

// Cut the mesh along the plane x = x0 where yStart <= y < yEnd, as node splitting does:
// every node on that part of the plane gets a copy, which the elements on the +x side
// take. Returns the elements changed. A crack front runs along y = yEnd (those nodes are
// not split) unless yEnd is beyond the block.
std::vector<int32_t> cut(sim::TetMesh& m, const sim::Material& mat, double x0, double yStart, double yEnd) {
  const double eps = 1e-9;
  std::vector<int32_t> copy(m.nodeCount(), -1);
  const std::size_t nodes = m.nodeCount();
  for (std::size_t n = 0; n < nodes; ++n)
    if (std::abs(m.material[n].x() - x0) < eps && m.material[n].y() > yStart - eps && m.material[n].y() < yEnd - eps) {
      copy[n] = m.addNode(m.material[n]);
      m.world[copy[n]] = m.world[n];
      m.velocity[copy[n]] = m.velocity[n];
    }
  std::vector<int32_t> changed;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    sim::Tet& t = m.elements[e];
    const double cx = 0.25 * (m.material[t[0]] + m.material[t[1]] + m.material[t[2]] + m.material[t[3]]).x();
    if (cx < x0) continue;
    bool touched = false;
    for (int32_t& i : t)
      if (i < int32_t(nodes) && copy[i] >= 0) {
        i = copy[i];
        touched = true;
      }
    if (touched) changed.push_back(int32_t(e));
  }
  m.initialize(mat);
  return changed;
}

bool sameBoundary(const MeshBoundary& x, const MeshBoundary& y) {
  return x.elements == y.elements && x.faceMask == y.faceMask && x.nodes == y.nodes && x.nodeArea == y.nodeArea &&
         x.faces == y.faces && x.nodeIndex == y.nodeIndex;
}

TEST(MeshBoundary, UpdateAfterACutEqualsAFreshBoundary) {
  const sim::Material mat = breakableMaterial();
  sim::Body body = blockBody("block", 3, 3, 3, Vec3(kSize, kSize, kSize), mat, Vec3::Zero());
  MeshBoundary boundary = meshBoundary(body.mesh);
  // 6 sides of 3 x 3 squares, two triangles each.
  EXPECT_EQ(boundary.faces.size(), 108u);
  const std::vector<sim::Tet> before = body.mesh.elements;
  const std::vector<int32_t> changed = cut(body.mesh, mat, kSize / 3, -1.0, 1.0);  // right through
  // Recheck every element around a node of a changed element, old version and new.
  const sim::TetMesh& m = body.mesh;
  std::set<int32_t> recheck(changed.begin(), changed.end());
  for (int32_t e : changed)
    for (const sim::Tet& t : {before[e], m.elements[e]})
      for (int32_t n : t)
        for (int32_t k = m.incidenceStart[n]; k < m.incidenceStart[n + 1]; ++k) recheck.insert(m.incidence[k] / 4);
  const std::vector<int32_t> list(recheck.begin(), recheck.end());
  updateMeshBoundary(m, boundary, list);
  EXPECT_TRUE(sameBoundary(boundary, meshBoundary(m)));
  // The cut adds both of its faces: 3 x 3 squares, two triangles each, twice.
  EXPECT_EQ(boundary.faces.size(), 108u + 36u);
}

TEST(MeshProximity, NeighboursAreTheNodesOfTheElementsAround) {
  const sim::Material mat = breakableMaterial();
  const sim::Body body = blockBody("block", 2, 2, 2, Vec3(kSize, kSize, kSize), mat, Vec3::Zero());
  const sim::TetMesh& m = body.mesh;
  const NodeNeighbours nb = nodeNeighbours(m);
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    std::set<int32_t> expected;
    for (const sim::Tet& t : m.elements)
      if (std::find(t.begin(), t.end(), int32_t(n)) != t.end())
        for (int32_t v : t)
          if (v != int32_t(n)) expected.insert(v);
    EXPECT_EQ(nb.of[n], std::vector<int32_t>(expected.begin(), expected.end())) << "node " << n;
  }
}

// Same-body pairs joined by an edge are left out: that prunes most pairs of one piece
// (those left cannot overlap either: they are the discretisation's, boxes of tets
// touching across a cube), and keeps the pairs across a cut, except at its front.
TEST(MeshProximity, SelfPairsAcrossACutAreKeptAndNeighboursLeftOut) {
  const sim::Material mat = breakableMaterial();
  std::vector<sim::Body> bodies;
  bodies.push_back(blockBody("block", 3, 3, 3, Vec3(kSize, kSize, kSize), mat, Vec3::Zero()));
  const auto pairsOf = [&](bool withNeighbours) {
    // Every element (the interior ones too, which the cut brings to the surface).
    std::vector<int32_t> all(bodies[0].mesh.elementCount());
    for (std::size_t e = 0; e < all.size(); ++e) all[e] = int32_t(e);
    BroadPhaseInput input{{all}, {1}, {}};
    if (withNeighbours) input.neighbours.push_back(nodeNeighbours(bodies[0].mesh));
    FclBroadPhase fcl;
    const auto pairs = fcl.findPairs(bodies, input, 1e-4);
    EXPECT_EQ(pairs, bruteForcePairs(bodies, input, 1e-4));
    return pairs;
  };
  const std::size_t sharingNoNode = pairsOf(false).size();
  const std::vector<CandidatePair> uncut = pairsOf(true);
  EXPECT_LT(3 * uncut.size(), sharingNoNode) << "most pairs sharing no node are one edge apart";

  cut(bodies[0].mesh, mat, kSize / 3, -1.0, 2 * kSize / 3);  // a crack across two thirds of it
  const sim::TetMesh& m = bodies[0].mesh;
  const NodeNeighbours nb = nodeNeighbours(m);
  const auto centroid = [&](int32_t e) {
    const sim::Tet& t = m.elements[e];
    return Vec3(0.25 * (m.material[t[0]] + m.material[t[1]] + m.material[t[2]] + m.material[t[3]]));
  };
  std::size_t across = 0;
  for (const CandidatePair& p : pairsOf(true)) {
    EXPECT_FALSE(nearInMesh(nb, m, p.a.element, p.b.element));
    if (std::binary_search(uncut.begin(), uncut.end(), p)) continue;
    // A pair the cut made: one element on each side, at least one by the cut part.
    const Vec3 ca = centroid(p.a.element), cb = centroid(p.b.element);
    EXPECT_LT((ca.x() - kSize / 3) * (cb.x() - kSize / 3), 0);
    EXPECT_LT(std::min(ca.y(), cb.y()), 2 * kSize / 3);
    ++across;
  }
  // Both faces of the cut, 3 x 2 squares of 2 triangles, see each other: at least one
  // pair per triangle.
  EXPECT_GE(across, 12u);
}

// Two blocks touching, the first cut in two steps: a crack across two thirds of it, then
// run through.
struct CutScene {
  sim::Material mat = breakableMaterial();
  std::vector<sim::Body> bodies;
  CutScene() {
    bodies.push_back(blockBody("block", 3, 3, 3, Vec3(kSize, kSize, kSize), mat, Vec3::Zero()));
    bodies.push_back(blockBody("other", 2, 2, 2, Vec3(kSize, kSize, kSize), mat, Vec3(0.01, 0.02, 0.0895)));
  }
  void partialCut() { cut(bodies[0].mesh, mat, kSize / 3, -1.0, 2 * kSize / 3); }
  void throughCut() { cut(bodies[0].mesh, mat, kSize / 3, 2 * kSize / 3, 1.0); }
  // A fresh brute-force search as the contact's settings define it.
  std::vector<CandidatePair> fresh(TetContactSettings::Self self, double margin) const {
    BroadPhaseInput input;
    for (const sim::Body& b : bodies) {
      input.elements.push_back(meshBoundary(b.mesh).elements);
      input.selfContact.push_back(b.material.breakable());
      input.neighbours.push_back(nodeNeighbours(b.mesh));
      input.fragment.emplace_back();
      if (self == TetContactSettings::Self::Breakable) sim::fragments(b.mesh, &input.fragment.back());
    }
    return bruteForcePairs(bodies, input, margin);
  }
};

bool anyPairWithin(const std::vector<CandidatePair>& pairs, int32_t body) {
  return std::any_of(pairs.begin(), pairs.end(), [&](const CandidatePair& p) { return p.a.body == body && p.b.body == body; });
}

// After a cut the candidate list is patched, not rebuilt, and equals a fresh search
// (self contact across partial cracks on, so the first cut has pairs to patch in).
TEST(TetContact, PatchedCandidatesEqualAFreshSearchAfterACut) {
  CutScene scene;
  std::vector<sim::Body>& bodies = scene.bodies;
  TetContactSettings settings;
  settings.self = TetContactSettings::Self::All;
  TetContact contact(settings);
  sim::NodeForces f(2);
  const auto step = [&] {
    for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
    contact.addForces(bodies, 0, f);
  };
  const auto fresh = [&] { return scene.fresh(settings.self, contact.margin()); };
  step();
  EXPECT_EQ(contact.candidates(), fresh());
  scene.partialCut();
  step();
  EXPECT_EQ(contact.statistics().meshChanges, 1);
  EXPECT_EQ(contact.statistics().patches, 1);
  EXPECT_EQ(contact.statistics().rebuilds, 1);
  EXPECT_EQ(contact.candidates(), fresh());
  EXPECT_TRUE(anyPairWithin(contact.candidates(), 0)) << "pairs across the partial crack";
  // And again, the crack run through the block.
  scene.throughCut();
  step();
  EXPECT_EQ(contact.statistics().patches, 2);
  EXPECT_EQ(contact.candidates(), fresh());
}

// By default only fragments collide: nothing across the partial crack, and once the
// crack runs through, a fresh search (a new fragment is not a local change) finds the
// pairs between the two pieces.
TEST(TetContact, DefaultSelfContactIsBetweenFragmentsOnly) {
  CutScene scene;
  std::vector<sim::Body>& bodies = scene.bodies;
  TetContact contact;
  sim::NodeForces f(2);
  const auto step = [&] {
    for (int b = 0; b < 2; ++b) f[b].assign(bodies[b].mesh.nodeCount(), Vec3::Zero());
    contact.addForces(bodies, 0, f);
  };
  const auto fresh = [&] { return scene.fresh(TetContactSettings::Self::Breakable, contact.margin()); };
  step();
  scene.partialCut();
  step();
  EXPECT_EQ(contact.statistics().patches, 1);
  EXPECT_EQ(contact.candidates(), fresh());
  EXPECT_FALSE(anyPairWithin(contact.candidates(), 0)) << "no pairs across a crack that has not run through";
  scene.throughCut();
  step();
  EXPECT_EQ(contact.statistics().patches, 1);
  EXPECT_EQ(contact.statistics().rebuilds, 2);
  EXPECT_EQ(contact.candidates(), fresh());
  EXPECT_TRUE(anyPairWithin(contact.candidates(), 0)) << "the two fragments see each other";
}


// Overlap the two faces of a crack already had when it ran through is allowed, not
// pushed out at once (that stored penalty energy made bowl_4 run away): no force then;
// pressing further in is resisted as contact from there on; once the pieces have come
// apart the allowance is gone and the same overlap is resisted in full.
TEST(TetContact, OverlapPresentWhenFragmentsFormIsAllowedAndShrinks) {
  for (const ContactLaw law : {ContactLaw::Paper, ContactLaw::Potential}) {
    SCOPED_TRACE(law == ContactLaw::Paper ? "paper law" : "potential law");
    const sim::Material mat = breakableMaterial();
    std::vector<sim::Body> bodies;
    bodies.push_back(blockBody("block", 3, 3, 3, Vec3(kSize, kSize, kSize), mat, Vec3::Zero()));
    sim::TetMesh& m = bodies[0].mesh;
    TetContactSettings settings;
    settings.law = law;
    TetContact contact(settings);
    sim::NodeForces f(1);
    const auto step = [&] {
      f[0].assign(m.nodeCount(), Vec3::Zero());
      contact.addForces(bodies, 0, f);
    };
    step();
    const double x0 = kSize / 3;
    cut(m, mat, x0, -1.0, 1.0);  // through at once: two fragments
    ASSERT_EQ(sim::fragments(m).size(), 2u);
    std::vector<uint8_t> right(m.nodeCount(), 0);  // nodes of the +x piece
    for (const sim::Tet& t : m.elements)
      if (0.25 * (m.material[t[0]] + m.material[t[1]] + m.material[t[2]] + m.material[t[3]]).x() > x0)
        for (int32_t n : t) right[n] = 1;
    const double d = 1e-3;  // under the margin, as motion between two list builds is
    const auto shift = [&](double dx) {
      for (std::size_t n = 0; n < m.nodeCount(); ++n)
        if (right[n]) m.world[n].x() += dx;
    };
    const auto pushOnRight = [&] {
      double fx = 0;
      for (std::size_t n = 0; n < m.nodeCount(); ++n)
        if (right[n]) fx += f[0][n].x();
      return fx;
    };
    shift(-d);  // the crack's faces passed 1 mm into each other before it ran through
    step();
    ASSERT_GT(contact.margin(), d);
    EXPECT_GT(contact.candidates().size(), 0u);
    EXPECT_EQ(contact.statistics().lastContacts, 0u) << "the overlap found at the split is allowed";
    EXPECT_EQ(pushOnRight(), 0.0);
    shift(-d);  // pressed 1 mm further: resisted, pushing the right piece back out
    step();
    const double pressed = pushOnRight();
    EXPECT_GT(pressed, 0.0);
    shift(3 * d);  // 1 mm apart: the allowances shrink to nothing
    step();
    EXPECT_EQ(pushOnRight(), 0.0);
    shift(-2 * d);  // 1 mm in again, now resisted in full
    step();
    const double full = pushOnRight();
    // Flat faces: the overlap grows linearly with depth, so 1 mm past the allowance and
    // 1 mm in from contact give the same penalty (0.07% apart observed, 514 N: the
    // pairs' patches and normals at the block's edges differ a little between the two
    // states; 0.5% allows for that, far below the 100% an unallowed overlap adds).
    EXPECT_GT(full, 0.0);
    if (law == ContactLaw::Paper) {
      EXPECT_NEAR(full, pressed, 0.005 * full);
    } else {
      // The potential law's force is per pair, k (V - V0) dV: a tet's section changes with
      // depth, so a pair's V is not linear in it even where the sum over pairs is, and the
      // two states differ (measured 266 N pressed against 348 N full). What holds is the
      // allowance's effect, far below the 100% more an unallowed overlap would add: within
      // a factor 1.5 either way.
      EXPECT_GT(pressed, full / 1.5);
      EXPECT_LT(pressed, full * 1.5);
    }
  }
}

}  // namespace
}  // namespace fracture::collide
