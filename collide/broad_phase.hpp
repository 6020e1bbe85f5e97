#pragma once
// Candidate element pairs for tet-tet contact: every pair of participating elements whose
// axis-aligned boxes, inflated by a margin, overlap; pairs of one body that share a node
// are left out (neighbours in a conforming mesh never overlap with volume). An FCL
// dynamic AABB tree does the search (one tree per body: pairs between two bodies come
// from tree-vs-tree traversal, pairs within a body from its own tree when that body
// takes self contact); bruteForcePairs is the O(n^2) reference the tests compare it with.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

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
};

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

private:
  struct Trees;
  std::unique_ptr<Trees> trees_;
};

}  // namespace fracture::collide
