#pragma once
// Contact between the tetrahedra of deformable bodies, and between the fragments of one
// body after fracture: the overlap-volume penalty of O'Brien & Hodgins 1999 sec. 3.3
// (docs/method.md sec. 4), with FCL pruning the pairs.
//
// Per step:
//  - Only elements that reach the surface (original or crack) take part, those with a
//    boundary node (collide/boundary.hpp says why not only those with a boundary face),
//    recomputed when a body's element or node count changes
//    (every remesh adds nodes, so a count is a sufficient generation stamp).
//  - After such a local change (ids kept, elements modified or appended), the candidate
//    list is patched rather than rebuilt: the pairs of the elements around what changed
//    are dropped and found again by querying their boxes against the FCL trees
//    (patchAfterMeshChange). A crack running splits nodes on most steps, and a full
//    rebuild each time cost 27 ms on slab_pull's 4k elements.
//  - Broad phase (collide/broad_phase.hpp): element boxes inflated by `margin` on every
//    side; the candidate list stays valid while no boundary node has moved more than
//    `margin` from where it was when the list was built (two boxes apart by more than
//    2 margin cannot touch before one of their nodes has moved more than margin), so it is
//    rebuilt only then, or after a mesh change. Pairs sharing a node are skipped.
//  - A list known empty is not searched for: when no body can pair with itself (self
//    contact off, or fragments only and the body still one fragment) and no two bodies'
//    node bounds at the reference positions, inflated by the margin, meet, the broad phase
//    would find no pair, so the trees are dropped and the list is set empty without them
//    (rebuilt afresh, as a checkpoint's are, when a pair becomes possible). The list, its
//    reference positions and what a checkpoint keeps are those of the search, so the
//    bits are too; an unbroken bowl falling alone no longer pays a tree refit and a
//    self-search that found nothing at every rebuild. With a fragment count of one the
//    search within that body's tree is skipped in any case (pairsWithinBody).
//  - Narrow phase on every cached pair, in parallel: the exact intersection P of the two
//    tets, its volume V and the contact law (contact_law.hpp). Each element of the list is
//    prepared once per step (prepareTet: box, own frame, face planes), and each pair first
//    tries the one test that found it apart on the step before (separatedBy: a box axis or
//    one face plane); most candidates are apart (97% on wall.yaml), most stay apart by the
//    same test, and the result is intersectTets's, bit for bit. A pair found apart with
//    room to spare carries a gap certificate (collide/gap_certificate.hpp) and is not
//    tested at all while its nodes' displacements since the list was built cannot have
//    used that room up: the same bits again (80% of the tests on wall.yaml, which is
//    only 11% of its narrow phase). The potential law (the default) gives node i the
//    force -(k V + c Vdot) dV/dx_i with dV/dx_i from P's
//    polygons (overlapGradient); the paper's law gives f_n = max(0, k V - z A v_n) along
//    the area-weighted normal n of the polygons on the two bodies' surfaces
//    (surfaceAreaNormal; all faces when no surface face is inside, separatingDirection),
//    A = |N|, at the overlap centroid c. Friction in both at c, split by barycentric
//    weights. Net force and moment zero in both: momentum conserved.
//  - Overlap a pair already had when it became a candidate within one body (the faces
//    of a crack that has just run through, or a pinched node separated, were left out
//    while they were one piece, and may have passed into each other by then) is an
//    allowance V0: the penalty acts on max(0, V - V0), and V0 only shrinks, to the least
//    overlap seen since (gone once the pair has come apart). Without it the penalty's
//    stored energy k V^2 / 2A appeared at once: bowl_4 with pinch separation gained 6 J
//    on 4.8 J in 0.5 ms (7 ms in) and stopped for runaway energy.
//  - Gathered in the sorted pair order: bit-identical results for any thread count.
#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

#include "collide/boundary.hpp"
#include "collide/broad_phase.hpp"
#include "collide/contact_law.hpp"
#include "collide/restitution.hpp"
#include "collide/shared_stick_cap.hpp"
#include "collide/gap_certificate.hpp"
#include "collide/tet_intersection.hpp"
#include "sim/external_force.hpp"

namespace fracture::collide {

struct TetContactSettings {
  /// Potential (E = k V^2 / 2, the default) or Paper (f = k V n); contact_law.hpp.
  ContactLaw law = ContactLaw::Potential;
  /// Penalty stiffness k: N/m^5 for the potential law, N/m^3 for the paper's and for
  /// node penetration. 0: automatic, the smaller of the two bodies' automatic stiffness
  /// (automaticPotentialStiffness, or (lambda + 2 mu) / h: contact_bounds.hpp).
  double stiffness = 0;
  /// Normal damping as a fraction of the pair's impedance Z = Za Zb / (Za + Zb), Z = rho c
  /// (the damper that absorbs a normally incident wave between two half-spaces is
  /// Z v_rel with this Z; 0.5 as for the ground).
  double damping = 0.5;
  double friction = 0;             ///< Coulomb coefficient (0: off)
  double frictionVelocity = 1e-3;  ///< m/s, see FrictionSettings
  /// The share of normal speed two pieces keep when they bounce apart (restitution.hpp,
  /// PairRestitution): overlap volumes only. 1: no damper.
  double restitution = 0.3;
  /// Box inflation, m. 0: automatic, 0.2 x the smallest mean element altitude of the bodies.
  double margin = 0;
  /// Which bodies collide with themselves: Breakable (the default: the fragments of a body
  /// that can break collide with each other, not the faces of a crack that has not run
  /// through), All (every body, any two of its parts not one edge apart, across partial
  /// cracks too), or None. Distinct bodies always collide.
  /// Why Breakable leaves partial cracks out: penalty contact across the faces of a
  /// crack still held at its front pumped energy into a bowl dropped on the floor (17
  /// splits, runaway at 0.024 s even at a third of the step), while elasticity at the
  /// front already keeps such faces from passing far through each other.
  enum class Self { Breakable, All, None } self = Self::Breakable;
  /// The criterion (docs/method.md sec. 4): OverlapVolume (the default, robust) or
  /// NodePenetration, the paper's cheaper alternative (tet_node_contact.cpp): each surface
  /// node inside an element of the other side is pushed out through that element's
  /// nearest surface face with the pressure (k / 2) d over the node's area facing it
  /// (half, because both sides' nodes push: two flat faces pressed d together then carry
  /// k A d, as with overlap volumes). Misses edge-edge crossings and can lock when a node
  /// passes an element with no surface face.
  enum class Method { OverlapVolume, NodePenetration } method = Method::OverlapVolume;
  /// Skip the narrow-phase test of pairs a gap certificate shows apart
  /// (collide/gap_certificate.hpp). It changes the cost, never the result; off only to
  /// test that.
  bool gapCertificates = true;
  /// Set the candidate list empty without the trees when no pair is possible (see the
  /// header comment). It changes the cost, never the result; off only to test that.
  bool skipKnownEmpty = true;
};

struct TetContactStatistics {
  long long steps = 0;          ///< addForces calls
  long long rebuilds = 0;       ///< candidate lists built (searched or known empty)
  long long searches = 0;       ///< FCL tree searches: list rebuilds and patches that searched
  long long knownEmpty = 0;     ///< list rebuilds and patches that needed no search (no pair possible)
  long long meshChanges = 0;    ///< boundary recomputations after a remesh
  long long patches = 0;        ///< of those, the ones that patched the candidate list locally
  long long pairTests = 0;      ///< narrow-phase pair tests
  long long contacts = 0;       ///< pairs with overlap volume, summed over steps
  long long certifiedApart = 0; ///< of pairTests, the ones a gap certificate skipped
  std::size_t candidatePairs = 0;  ///< in the current list
  std::size_t lastContacts = 0;    ///< in the last step
  double broadSeconds = 0;      ///< wall time in the broad phase (boundary, boxes, trees)
  double narrowSeconds = 0;     ///< wall time in the narrow phase and the gather
};

class TetContact : public sim::ExternalForce {
public:
  explicit TetContact(TetContactSettings settings = {})
      : settings_(settings), restitution_(settings.restitution) {}
  std::string_view name() const override { return "tet_contact"; }
  void addForces(std::span<const sim::Body> bodies, double time, sim::NodeForces& force) override;
  /// At each node: potential law 1.25 k S'_i, S'_i = potentialRowPerNodeMass, and no
  /// damping term (the law caps its damping). Paper law and node penetration: 2 k S_i
  /// with S_i = sectionPerNodeMass (contact_bounds.hpp), twice the ground's, since both
  /// sides move, and the damping rate 2 z max S_i.
  void addNodeOmegaSq(const sim::Body& body, std::vector<double>& nodeOmegaSq) const override;
  bool markNodesInReach(std::span<const sim::Body> bodies, std::size_t b, double reach,
                        std::vector<std::uint8_t>& mark) const override;
  double dampingRateBound(const sim::Body& body) const override;
  /// The contact law's energy (k V^2 / 2, or the paper law's k V^2 / (2 A)) summed over
  /// the candidate pairs at the current positions, as the world's elastic energy is
  /// (taking it from the last addForces, one step old, made the undamped energy test's
  /// total oscillate by the step's share of the contact's energy change). Node
  /// penetration: the last addForces's.
  double potentialEnergy(std::span<const sim::Body> bodies) const override;
  // The step the dampers' and the friction's caps take (sim/external_force.hpp).
  void beginStep(double h) override { step_ = h; }
  // Checkpoints (collide/contact_state.cpp): stiffness per body, margin, the candidate
  // pairs with the positions they were found at, the step last begun (not the statistics).
  void saveState(sim::StateWriter& out, std::span<const sim::Body> bodies) const override;
  void loadState(sim::StateReader& in, std::span<const sim::Body> bodies) override;

  const TetContactSettings& settings() const { return settings_; }
  const TetContactStatistics& statistics() const { return stats_; }
  const std::vector<CandidatePair>& candidates() const { return pairs_; }
  /// The margin in use (after the first addForces when automatic), m.
  double margin() const { return margin_; }
  /// Total contact force on each body in the last addForces, N (for tests and logs).
  const std::vector<sim::Vec3>& bodyForces() const { return bodyForce_; }

private:
  bool selfContact(const sim::Body& body) const;
  /// Fills input_.fragment[b] (Breakable self contact) and returns the fragment count.
  std::size_t findFragments(std::span<const sim::Body> bodies, std::size_t b);
  void refreshBoundaries(std::span<const sim::Body> bodies);
  bool patchAfterMeshChange(std::span<const sim::Body> bodies);
  bool movedBeyondMargin(std::span<const sim::Body> bodies) const;
  /// Whether the broad phase would find no pair at all for input_ and reference_: no body
  /// takes pairs within itself (pairsWithinBody) and no two bodies' node bounds at their
  /// reference positions, inflated by the margin, overlap (every element box lies in its
  /// body's). False when skipKnownEmpty is off.
  bool listKnownEmpty(std::span<const sim::Body> bodies) const;
  void rebuildPairs(std::span<const sim::Body> bodies);
  double stiffnessOf(const sim::Body& body) const;
  bool potential() const;
  /// The law's view of pair p at the current positions with overlap allowance `allowed`
  /// (patch.volume = 0 when it does not touch beyond it); returns the whole overlap
  /// volume (0 when apart), which the allowance shrinks to.
  /// [body][element] the elements of the pairs to be tested, prepared at the current
  /// positions (prepareTet: box, own frame, face planes), the others left as they were:
  /// each element meets many others, and this is what intersectTets would compute for it
  /// in every one of those pairs.
  using PreparedElements = std::vector<std::vector<PreparedTet>>;
  using ElementMask = std::vector<std::vector<uint8_t>>;  // [body][element] 1: wanted
  /// The elements of the pairs `which` (indices into pairs_; all pairs when null).
  ElementMask elementsOf(std::span<const sim::Body> bodies, const std::vector<std::size_t>* which) const;
  /// elementsOf all pairs, kept while the list is unchanged (listVersion_).
  const ElementMask& listElements(std::span<const sim::Body> bodies);
  /// Prepares the `used` elements (the others are left as they were).
  void prepareElements(std::span<const sim::Body> bodies, const ElementMask& used, PreparedElements& prepared) const;
  /// reach_ of the `used` elements (gap certificates), at the current positions.
  void reachElements(std::span<const sim::Body> bodies, const ElementMask& used);
  /// Certificates of pairs with an element whose nodes differ from the last step's dropped.
  void dropStaleCertificates(std::span<const sim::Body> bodies);
  /// `separation`: the test that separated the pair last (TetIntersection::separation),
  /// tried first and updated; it changes the cost, never the result.
  double buildPatch(std::span<const sim::Body> bodies, const PreparedElements& prepared, const CandidatePair& p,
                    double allowed, std::int8_t& separation, ContactPatch& patch) const;  ///< the potential law on overlap volumes (not node penetration)
  void overlapForces(std::span<const sim::Body> bodies, sim::NodeForces& force);
  void nodePenetrationForces(std::span<const sim::Body> bodies, sim::NodeForces& force);
  void buildNodeCandidates(std::span<const sim::Body> bodies);
  /// After the candidate list changed from `previous`: allowances of the pairs kept, the
  /// current overlap volume as the allowance of same-body pairs that are new.
  void carryAllowances(std::span<const sim::Body> bodies, const std::vector<CandidatePair>& previous,
                       const std::vector<double>& previousAllowance);

  TetContactSettings settings_;
  TetContactStatistics stats_;
  std::vector<MeshBoundary> boundary_;        // [body]
  std::vector<std::size_t> elementCount_, nodeCount_;  // [body], as when boundary_ was built
  std::vector<std::vector<sim::Tet>> elementsSeen_;     // [body] element list then
  std::vector<std::size_t> fragmentCount_;              // [body] then, for Breakable self contact
  mutable std::map<const sim::Body*, double> stiffness_;  // automatic, fixed at first sight
  SharedStickCap stickCap_;  // the friction's cap over pairs sharing a node, per step
  std::vector<std::vector<sim::Vec3>> reference_;  // [body][node] positions at the last rebuild
  BroadPhaseInput input_;
  FclBroadPhase broad_;
  std::vector<CandidatePair> pairs_;
  PreparedElements prepared_;      // overlapForces' scratch (kept for its allocations)
  std::vector<std::int8_t> separation_;  // [pair] the test that last found it apart (buildPatch)
  std::vector<double> allowance_;  // [pair] overlap volume V0 not penalised, m^3 (see above)
  std::vector<GapCertificate> certificate_;         // [pair] (gap_certificate.hpp)
  // Counts the changes of pairs_ (rebuilds, patches, checkpoint loads): listElements_ is
  // elementsOf all pairs of version listElementsVersion_.
  std::uint64_t listVersion_ = 0, listElementsVersion_ = ~std::uint64_t(0);
  ElementMask listElements_;
  // markNodesInReach's nodes per body for list version reachNodesVersion_ (it asks at
  // every step; the list changes far less often).
  mutable std::vector<std::vector<std::uint8_t>> reachNodes_;
  mutable std::uint64_t reachNodesVersion_ = ~std::uint64_t(0);
  std::vector<std::vector<ElementReach>> reach_;     // [body][element] this step
  std::vector<std::vector<sim::Tet>> nodesSeen_;     // [body][element] nodes at the last step
  NodePaths paths_;  // the nodes' paths since the list was built (gap_certificate.hpp)
  // NodePenetration: (surface node, element of the other side) candidates from pairs_.
  struct NodeCandidate {
    int32_t nodeBody, node, tetBody, tet;
    friend bool operator<(const NodeCandidate& x, const NodeCandidate& y) {
      return std::tie(x.nodeBody, x.node, x.tetBody, x.tet) < std::tie(y.nodeBody, y.node, y.tetBody, y.tet);
    }
    friend bool operator==(const NodeCandidate& x, const NodeCandidate& y) = default;
  };
  std::vector<NodeCandidate> nodeCandidates_;
  std::vector<std::vector<sim::Vec3>> areaNormal_;  // [body][boundary node]
  bool pairsValid_ = false;
  // The trees were dropped because the list was known empty: built afresh from
  // elementsSeen_ and reference_ (as loadState does) when a search is next needed.
  bool treesDeferred_ = false;
  double margin_ = 0;
  double energy_ = 0;
  double step_ = 0;  // s, the step being taken (beginStep); 0 before the first
  PairRestitution restitution_;  // per-pass scratch and fragment labels (no state)
  std::vector<sim::Vec3> bodyForce_;
};

}  // namespace fracture::collide
