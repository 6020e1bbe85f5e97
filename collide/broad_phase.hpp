#pragma once
// Candidate element pairs for tet-tet contact: every pair of participating elements whose
// axis-aligned boxes, inflated by a margin, overlap; pairs of one body that share a node
// are left out, and so are pairs one edge apart when the input gives the body's node
// neighbours (collide/mesh_proximity.hpp: neighbours in a conforming mesh never overlap
// with volume). An FCL
// dynamic AABB tree does the search (one tree per body: pairs between two bodies come
// from tree-vs-tree traversal, pairs within a body from its own tree when that body
// takes self contact); bruteForcePairs is the O(n^2) reference the tests compare it with.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "collide/mesh_proximity.hpp"
#include "sim/body.hpp"

namespace fracture::collide {

/// One element of one body.
struct ElementRef {
  int32_t body = 0;
  int32_t element = 0;
  friend bool operator<(const ElementRef& x, const ElementRef& y) {
    return x.body != y.body ? x.body < y.body : x.element < y.element;
  }
  friend bool operator==(const ElementRef& x, const ElementRef& y) = default;
};

/// A candidate pair, always with a < b, so a sorted list has one canonical order.
struct CandidatePair {
  ElementRef a, b;
  friend bool operator<(const CandidatePair& x, const CandidatePair& y) {
    return x.a == y.a ? x.b < y.b : x.a < y.a;
  }
  friend bool operator==(const CandidatePair& x, const CandidatePair& y) = default;
};

/// What takes part: per body, the elements (ascending ids) and whether pairs within the
/// body are wanted (fragments of a breaking body, or a body that can fold onto itself).
struct BroadPhaseInput {
  std::vector<std::vector<int32_t>> elements;  // [body] -> element ids
  std::vector<uint8_t> selfContact;            // [body]
  /// [body] node neighbours: same-body pairs nearInMesh are left out. A body without them
  /// (or a shorter vector) leaves out only the pairs sharing a node.
  std::vector<NodeNeighbours> neighbours;
  /// [body][element] fragment index: when given, same-body pairs of one fragment are left
  /// out too (contact between fragments only, not across a crack that has not run through).
  std::vector<std::vector<int32_t>> fragment;
};

/// Whether the broad phase leaves out the same-body pair (e, f) of body b.
bool excludedSelfPair(const sim::TetMesh& mesh, const BroadPhaseInput& input, int32_t b, int32_t e, int32_t f);

/// Whether body b can have a same-body pair at all: it takes self contact and, when
/// fragments are given, has elements in two of them (one fragment: every same-body pair
/// is left out, so the search within its tree is skipped, with the same pairs).
bool pairsWithinBody(const BroadPhaseInput& input, std::size_t b);

/// True if elements e and f of one mesh share a node.
bool shareNode(const sim::TetMesh& mesh, int32_t e, int32_t f);

/// Reference: all pairs whose world boxes inflated by `margin` (m, on every side) overlap
/// or touch, by testing every pair; sorted.
std::vector<CandidatePair> bruteForcePairs(std::span<const sim::Body> bodies, const BroadPhaseInput& input,
                                           double margin);

/// The same set from FCL's DynamicAABBTreeCollisionManager, sorted. The trees persist
/// between calls: with the same input (same bodies and element lists) the boxes are
/// refitted and the trees updated in place; call reset() after the input changes (a
/// remesh) to register the objects anew.
class FclBroadPhase {
public:
  FclBroadPhase();
  ~FclBroadPhase();
  FclBroadPhase(FclBroadPhase&&) noexcept;
  FclBroadPhase& operator=(FclBroadPhase&&) noexcept;

  std::vector<CandidatePair> findPairs(std::span<const sim::Body> bodies, const BroadPhaseInput& input,
                                       double margin);
  void reset();

  /// After a local mesh change that kept element ids (elements modified or appended, as
  /// splitting and remeshing do), on trees built by findPairs: the boxes of the `changed`
  /// elements ([body] -> ids, each in input.elements) are set from `reference` ([body] ->
  /// node positions the candidate list is valid about) and registered if new, and the
  /// pairs involving a changed element are returned, sorted. The boxes of the other
  /// elements are left as they were, so the caller's list stays valid for both.
  std::vector<CandidatePair> pairsOfChanged(std::span<const sim::Body> bodies, const BroadPhaseInput& input,
                                            double margin, const std::vector<std::vector<int32_t>>& changed,
                                            const std::vector<std::vector<sim::Vec3>>& reference);
  bool built() const;
  /// Trees afresh holding input.elements, with boxes from `elements` and `positions`
  /// ([body]; a checkpoint's element lists and reference positions), inflated by margin.
  void build(const BroadPhaseInput& input, double margin, const std::vector<std::vector<sim::Tet>>& elements,
             const std::vector<std::vector<sim::Vec3>>& positions);

private:
  struct Trees;
  std::unique_ptr<Trees> trees_;
};

}  // namespace fracture::collide
