#include "collide/broad_phase.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>

namespace fracture::collide {

using sim::Vec3;

bool shareNode(const sim::TetMesh& mesh, int32_t e, int32_t f) {
  const sim::Tet& a = mesh.elements[e];
  const sim::Tet& b = mesh.elements[f];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (a[i] == b[j]) return true;
  return false;
}

bool excludedSelfPair(const sim::TetMesh& mesh, const BroadPhaseInput& input, int32_t b, int32_t e, int32_t f) {
  if (e == f) return true;
  if (static_cast<std::size_t>(b) < input.fragment.size() && !input.fragment[b].empty() &&
      input.fragment[b][e] == input.fragment[b][f])
    return true;
  if (static_cast<std::size_t>(b) < input.neighbours.size() && !input.neighbours[b].empty())
    return nearInMesh(input.neighbours[b], mesh, e, f);
  return shareNode(mesh, e, f);
}

bool pairsWithinBody(const BroadPhaseInput& input, std::size_t b) {
  if (b >= input.selfContact.size() || !input.selfContact[b]) return false;
  if (b >= input.fragment.size() || input.fragment[b].empty()) return true;
  const std::vector<int32_t>& f = input.fragment[b];
  return std::any_of(f.begin(), f.end(), [&](int32_t x) { return x != f.front(); });
}

namespace {

struct Box {
  Vec3 lo, hi;
};

Box elementBox(const sim::Tet& t, const std::vector<Vec3>& x, double margin) {
  Box b{x[t[0]], x[t[0]]};
  for (int i = 1; i < 4; ++i) {
    b.lo = b.lo.cwiseMin(x[t[i]]);
    b.hi = b.hi.cwiseMax(x[t[i]]);
  }
  b.lo.array() -= margin;
  b.hi.array() += margin;
  return b;
}

Box elementBox(const sim::TetMesh& m, int32_t e, double margin) { return elementBox(m.elements[e], m.world, margin); }

bool overlap(const Box& x, const Box& y) {
  return (x.lo.array() <= y.hi.array()).all() && (y.lo.array() <= x.hi.array()).all();
}

// A leaf of the FCL tree whose world box is set directly (the fast path, docs/design.md,
// Libraries; the geometry is a placeholder FCL never looks at in a broad-phase-only query).
class ElementObject : public fcl::CollisionObjectd {
public:
  ElementObject(const std::shared_ptr<fcl::CollisionGeometryd>& g, ElementRef ref)
      : fcl::CollisionObjectd(g), ref(ref) {}
  void setBox(const Box& b) {
    aabb.min_ = b.lo;
    aabb.max_ = b.hi;
  }
  ElementRef ref;
};

struct Collector {
  std::span<const sim::Body> bodies;
  const BroadPhaseInput* input;
  std::vector<CandidatePair>* pairs;
};

bool collect(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* c = static_cast<Collector*>(data);
  ElementRef a = static_cast<ElementObject*>(o1)->ref;
  ElementRef b = static_cast<ElementObject*>(o2)->ref;
  if (b < a) std::swap(a, b);
  if (a.body == b.body && excludedSelfPair(c->bodies[a.body].mesh, *c->input, a.body, a.element, b.element))
    return false;
  // Only elements that take part now: the trees may still hold one that stopped (after a
  // patch), and the list must not depend on that history.
  const auto& ea = c->input->elements[a.body];
  const auto& eb = c->input->elements[b.body];
  if (!std::binary_search(ea.begin(), ea.end(), a.element) || !std::binary_search(eb.begin(), eb.end(), b.element))
    return false;
  c->pairs->push_back({a, b});
  return false;  // never stop early
}

}  // namespace

std::vector<CandidatePair> bruteForcePairs(std::span<const sim::Body> bodies, const BroadPhaseInput& input,
                                           double margin) {
  std::vector<ElementRef> refs;
  std::vector<Box> boxes;
  for (std::size_t b = 0; b < input.elements.size(); ++b)
    for (int32_t e : input.elements[b]) {
      refs.push_back({int32_t(b), e});
      boxes.push_back(elementBox(bodies[b].mesh, e, margin));
    }
  std::vector<CandidatePair> pairs;
  for (std::size_t i = 0; i < refs.size(); ++i)
    for (std::size_t j = i + 1; j < refs.size(); ++j) {
      const ElementRef a = refs[i], b = refs[j];
      if (a.body == b.body &&
          (!input.selfContact[a.body] || excludedSelfPair(bodies[a.body].mesh, input, a.body, a.element, b.element)))
        continue;
      if (overlap(boxes[i], boxes[j])) pairs.push_back({a, b});
    }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

struct FclBroadPhase::Trees {
  std::shared_ptr<fcl::CollisionGeometryd> placeholder = std::make_shared<fcl::Sphered>(0.0);
  std::vector<std::vector<std::unique_ptr<ElementObject>>> objects;  // [body]
  std::vector<std::vector<ElementObject*>> byElement;  // [body][element id], null if not registered
  std::vector<std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd>> managers;
  bool registered = false;
};

FclBroadPhase::FclBroadPhase() : trees_(std::make_unique<Trees>()) {}
FclBroadPhase::~FclBroadPhase() = default;
FclBroadPhase::FclBroadPhase(FclBroadPhase&&) noexcept = default;
FclBroadPhase& FclBroadPhase::operator=(FclBroadPhase&&) noexcept = default;

void FclBroadPhase::reset() {
  auto placeholder = trees_->placeholder;
  trees_ = std::make_unique<Trees>();
  trees_->placeholder = placeholder;
}

std::vector<CandidatePair> FclBroadPhase::findPairs(std::span<const sim::Body> bodies, const BroadPhaseInput& input,
                                                    double margin) {
  Trees& t = *trees_;
  const std::size_t nb = input.elements.size();
  if (!t.registered || t.objects.size() != nb) {
    std::vector<std::vector<sim::Tet>> elements(nb);
    std::vector<std::vector<Vec3>> positions(nb);
    for (std::size_t b = 0; b < nb; ++b) {
      elements[b] = bodies[b].mesh.elements;
      positions[b] = bodies[b].mesh.world;
    }
    build(input, margin, elements, positions);
  } else {
    for (std::size_t b = 0; b < nb; ++b) {
      for (auto& o : t.objects[b]) o->setBox(elementBox(bodies[b].mesh, o->ref.element, margin));
      t.managers[b]->update();
    }
  }
  Trees& u = *trees_;
  std::vector<CandidatePair> pairs;
  Collector c{bodies, &input, &pairs};
  for (std::size_t b = 0; b < nb; ++b) {
    if (u.objects[b].empty()) continue;
    if (pairsWithinBody(input, b)) u.managers[b]->collide(&c, collect);
    for (std::size_t o = b + 1; o < nb; ++o)
      if (!u.objects[o].empty()) u.managers[b]->collide(u.managers[o].get(), &c, collect);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

bool FclBroadPhase::built() const { return trees_->registered; }

void FclBroadPhase::build(const BroadPhaseInput& input, double margin,
                          const std::vector<std::vector<sim::Tet>>& elements,
                          const std::vector<std::vector<Vec3>>& positions) {
  reset();
  Trees& fresh = *trees_;
  const std::size_t nb = input.elements.size();
  fresh.objects.resize(nb);
  fresh.byElement.resize(nb);
  fresh.managers.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    std::vector<fcl::CollisionObjectd*> raw;
    fresh.byElement[b].assign(elements[b].size(), nullptr);
    for (int32_t e : input.elements[b]) {
      auto o = std::make_unique<ElementObject>(fresh.placeholder, ElementRef{int32_t(b), e});
      o->setBox(elementBox(elements[b][e], positions[b], margin));
      raw.push_back(o.get());
      fresh.byElement[b][e] = o.get();
      fresh.objects[b].push_back(std::move(o));
    }
    fresh.managers[b] = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    fresh.managers[b]->registerObjects(raw);
    fresh.managers[b]->setup();
  }
  fresh.registered = true;
}

std::vector<CandidatePair> FclBroadPhase::pairsOfChanged(std::span<const sim::Body> bodies,
                                                         const BroadPhaseInput& input, double margin,
                                                         const std::vector<std::vector<int32_t>>& changed,
                                                         const std::vector<std::vector<Vec3>>& reference) {
  Trees& t = *trees_;
  const std::size_t nb = input.elements.size();
  std::vector<ElementObject*> queries;
  for (std::size_t b = 0; b < nb; ++b) {
    // One rebalance per tree: FCL's single-object update and insert each mark the tree
    // for a rebalance, which update(vector) and setup() then do once.
    std::vector<fcl::CollisionObjectd*> refit;
    for (int32_t e : changed[b]) {
      if (t.byElement[b].size() <= std::size_t(e)) t.byElement[b].resize(e + 1, nullptr);
      ElementObject*& o = t.byElement[b][e];
      const Box box = elementBox(bodies[b].mesh.elements[e], reference[b], margin);
      if (!o) {
        auto fresh = std::make_unique<ElementObject>(t.placeholder, ElementRef{int32_t(b), e});
        o = fresh.get();
        o->setBox(box);
        t.objects[b].push_back(std::move(fresh));
        t.managers[b]->registerObject(o);
      } else {
        o->setBox(box);
        refit.push_back(o);
      }
      queries.push_back(o);
    }
    if (!refit.empty()) t.managers[b]->update(refit);
    t.managers[b]->setup();
  }
  std::vector<CandidatePair> pairs;
  Collector c{bodies, &input, &pairs};
  std::vector<uint8_t> within(nb);
  for (std::size_t b = 0; b < nb; ++b) within[b] = pairsWithinBody(input, b);
  for (ElementObject* q : queries) {
    const std::size_t b = q->ref.body;
    for (std::size_t o = 0; o < nb; ++o)
      if ((o != b || within[b]) && !t.objects[o].empty()) t.managers[o]->collide(q, &c, collect);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace fracture::collide
