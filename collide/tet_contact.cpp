#include "collide/tet_contact.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "collide/contact_bounds.hpp"
#include "collide/friction.hpp"
#include "collide/overlap_volume.hpp"
#include "sim/fragments.hpp"

namespace fracture::collide {

using sim::Body;
using sim::Vec3;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Narrow-phase result of one pair that touches: the forces on A's four nodes and B's
// four, and the stored energy.
struct Contact {
  std::size_t pair;
  std::array<Vec3, 8> force;
  double energy;
  Vec3 push;      // the law's normal force on side a, N (for the restitution damper)
  Vec3 point;     // the overlap's centroid, m
  double spring;  // dF/d(depth), N/m
  StickPatch stick;  // the friction as the shared cap sees it
  Vec3 friction;     // the law's f_t on side a, N
};

constexpr std::size_t kChunk = 512;  // pairs per parallel task; results kept per chunk

}  // namespace

bool TetContact::selfContact(const Body& body) const {
  switch (settings_.self) {
    case TetContactSettings::Self::All: return true;
    case TetContactSettings::Self::None: return false;
    default: return body.materials().anyBreakable();
  }
}

bool TetContact::potential() const {
  return settings_.law == ContactLaw::Potential && settings_.method == TetContactSettings::Method::OverlapVolume;
}

double TetContact::stiffnessOf(const Body& body) const {
  if (settings_.stiffness > 0) return settings_.stiffness;
  if (auto it = stiffness_.find(&body); it != stiffness_.end()) return it->second;
  return stiffness_[&body] = potential() ? automaticPotentialStiffness(body) : automaticStiffness(body);
}

std::size_t TetContact::findFragments(std::span<const Body> bodies, std::size_t b) {
  input_.fragment.resize(bodies.size());
  if (!input_.selfContact[b] || settings_.self != TetContactSettings::Self::Breakable) {
    input_.fragment[b].clear();
    return 0;
  }
  return sim::fragments(bodies[b].mesh, &input_.fragment[b]).size();
}

void TetContact::refreshBoundaries(std::span<const Body> bodies) {
  const auto t0 = Clock::now();
  boundary_.resize(bodies.size());
  elementCount_.resize(bodies.size());
  nodeCount_.resize(bodies.size());
  input_.elements.resize(bodies.size());
  input_.selfContact.resize(bodies.size());
  input_.neighbours.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    boundary_[b] = meshBoundary(m);
    elementCount_[b] = m.elementCount();
    nodeCount_[b] = m.nodeCount();
    input_.elements[b] = boundary_[b].elements;
    input_.selfContact[b] = selfContact(bodies[b]);
    input_.neighbours[b] = input_.selfContact[b] ? nodeNeighbours(m) : NodeNeighbours{};
    fragmentCount_.resize(bodies.size());
    fragmentCount_[b] = findFragments(bodies, b);
    elementsSeen_.resize(bodies.size());
    elementsSeen_[b] = m.elements;
  }
  if (!(margin_ > 0)) {
    if (settings_.margin > 0) {
      margin_ = settings_.margin;
    } else {
      double h = std::numeric_limits<double>::infinity();
      for (const Body& body : bodies)
        if (body.mesh.elementCount() > 0) h = std::min(h, sim::meanMinimumAltitude(body.mesh));
      margin_ = std::isfinite(h) ? 0.2 * h : 0.0;
    }
  }
  broad_.reset();
  pairsValid_ = false;
  treesDeferred_ = false;
  stats_.broadSeconds += secondsSince(t0);
}

bool TetContact::listKnownEmpty(std::span<const Body> bodies) const {
  if (!settings_.skipKnownEmpty || reference_.size() != bodies.size()) return false;
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (pairsWithinBody(input_, b)) return false;
  // Element boxes are the hull of their nodes' reference positions, each side moved out by
  // the margin; x - margin is monotone in x under rounding, so a body's bound below is
  // every box's bound below, and disjoint body bounds mean disjoint element boxes.
  std::vector<std::pair<Vec3, Vec3>> bounds;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (b >= input_.elements.size() || input_.elements[b].empty() || reference_[b].empty()) continue;
    Vec3 lo = reference_[b][0], hi = reference_[b][0];
    for (const Vec3& x : reference_[b]) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    lo.array() -= margin_;
    hi.array() += margin_;
    bounds.emplace_back(lo, hi);
  }
  for (std::size_t i = 0; i < bounds.size(); ++i)
    for (std::size_t j = i + 1; j < bounds.size(); ++j)
      if ((bounds[i].first.array() <= bounds[j].second.array()).all() &&
          (bounds[j].first.array() <= bounds[i].second.array()).all())
        return false;
  return true;
}

bool TetContact::movedBeyondMargin(std::span<const Body> bodies) const {
  // Every node, not only the boundary's: a participating element's box is the hull of
  // all four of its nodes.
  const double limit = margin_ * margin_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const std::vector<Vec3>& x = bodies[b].mesh.world;
    const std::vector<Vec3>& x0 = reference_[b];
    for (std::size_t n = 0; n < x.size(); ++n)
      if ((x[n] - x0[n]).squaredNorm() > limit) return true;
  }
  return false;
}

bool TetContact::patchAfterMeshChange(std::span<const Body> bodies) {
  if (!pairsValid_ || !(broad_.built() || treesDeferred_) || elementsSeen_.size() != bodies.size()) return false;
  const auto t0 = Clock::now();
  const std::size_t nb = bodies.size();
  std::vector<std::vector<int32_t>> modified(nb);
  std::size_t total = 0, elements = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    const std::vector<sim::Tet>& seen = elementsSeen_[b];
    if (m.elementCount() < seen.size() || m.nodeCount() < reference_[b].size()) return false;  // ids not kept
    for (std::size_t e = 0; e < m.elementCount(); ++e)
      if (e >= seen.size() || m.elements[e] != seen[e]) modified[b].push_back(int32_t(e));
    total += modified[b].size();
    elements += m.elementCount();
  }
  if (4 * total > elements) return false;  // not local: a rebuild is cheaper
  // A crack that has just run through joins pairs of the two new fragments far from any
  // change: search afresh then (rare: once per new fragment).
  if (fragmentCount_.size() != nb) return false;
  for (std::size_t b = 0; b < nb; ++b)
    if (findFragments(bodies, b) != fragmentCount_[b]) return false;

  // The elements whose candidate pairs may differ: the modified ones, every element
  // around a node of their old or new version (a node split removes edges, so pairs of
  // unmodified elements near it may stop being nearInMesh), and elements that start to
  // take part (a crack made their node a boundary node).
  std::vector<std::vector<int32_t>> affected(nb);
  std::vector<std::vector<uint8_t>> isAffected(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    std::vector<uint8_t> before(m.elementCount(), 0);
    for (int32_t e : input_.elements[b]) before[e] = 1;
    std::vector<uint8_t> node(m.nodeCount(), 0);
    for (int32_t e : modified[b]) {
      for (int32_t n : m.elements[e]) node[n] = 1;
      if (std::size_t(e) < elementsSeen_[b].size())
        for (int32_t n : elementsSeen_[b][e]) node[n] = 1;
    }
    std::vector<int32_t> touched;
    std::vector<uint8_t>& mark = isAffected[b];
    mark.assign(m.elementCount(), 0);
    for (int32_t e : modified[b]) mark[e] = 1;
    for (std::size_t n = 0; n < m.nodeCount(); ++n)
      if (node[n]) {
        touched.push_back(int32_t(n));
        for (int32_t k = m.incidenceStart[n]; k < m.incidenceStart[n + 1]; ++k) mark[m.incidence[k] / 4] = 1;  // e * 4 + corner
      }
    std::vector<int32_t> recheck;
    for (std::size_t e = 0; e < m.elementCount(); ++e)
      if (mark[e]) recheck.push_back(int32_t(e));
    updateMeshBoundary(m, boundary_[b], recheck);
    input_.elements[b] = boundary_[b].elements;
    if (input_.selfContact[b]) updateNodeNeighbours(m, input_.neighbours[b], touched);
    for (int32_t e : input_.elements[b])
      if (!before[e]) mark[e] = 1;
    std::vector<uint8_t> takesPart(m.elementCount(), 0);
    for (int32_t e : input_.elements[b]) takesPart[e] = 1;
    for (std::size_t e = 0; e < m.elementCount(); ++e)
      if (mark[e] && takesPart[e]) affected[b].push_back(int32_t(e));
    // New nodes are valid about where they are now (they were made where the node they
    // split from, or the edge they cut, is now).
    const std::size_t known = reference_[b].size();
    reference_[b].resize(m.nodeCount());
    for (std::size_t n = known; n < m.nodeCount(); ++n) reference_[b][n] = m.world[n];
    elementsSeen_[b] = m.elements;
    elementCount_[b] = m.elementCount();
    nodeCount_[b] = m.nodeCount();
  }
  std::erase_if(pairs_, [&](const CandidatePair& p) {
    return isAffected[p.a.body][p.a.element] || isAffected[p.b.body][p.b.element];
  });
  std::vector<CandidatePair> found;
  if (listKnownEmpty(bodies)) {
    // Nothing to find; the trees would miss these changes, so they go.
    if (broad_.built()) broad_.reset();
    treesDeferred_ = true;
    ++stats_.knownEmpty;
  } else {
    // Trees dropped while the list was empty: afresh, the boxes of the elements taking
    // part about their reference positions, which is what the kept trees would hold
    // after pairsOfChanged refits the changed ones.
    if (treesDeferred_) broad_.build(input_, margin_, elementsSeen_, reference_);
    treesDeferred_ = false;
    found = broad_.pairsOfChanged(bodies, input_, margin_, affected, reference_);
    ++stats_.searches;
  }
  const std::size_t kept = pairs_.size();
  pairs_.insert(pairs_.end(), found.begin(), found.end());
  std::inplace_merge(pairs_.begin(), pairs_.begin() + kept, pairs_.end());
  pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
  stats_.candidatePairs = pairs_.size();
  ++listVersion_;
  ++stats_.patches;
  if (settings_.method == TetContactSettings::Method::NodePenetration) buildNodeCandidates(bodies);
  stats_.broadSeconds += secondsSince(t0);
  return true;
}

void TetContact::rebuildPairs(std::span<const Body> bodies) {
  const auto t0 = Clock::now();
  reference_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) reference_[b] = bodies[b].mesh.world;
  paths_.clear();  // every certificate goes with the old reference; the paths start afresh
  if (listKnownEmpty(bodies)) {
    pairs_.clear();  // what the search would find
    if (broad_.built()) broad_.reset();
    treesDeferred_ = true;
    ++stats_.knownEmpty;
  } else {
    treesDeferred_ = false;  // dropped trees: findPairs builds them afresh
    pairs_ = broad_.findPairs(bodies, input_, margin_);
    ++stats_.searches;
  }
  pairsValid_ = true;
  ++listVersion_;
  ++stats_.rebuilds;
  stats_.candidatePairs = pairs_.size();
  if (settings_.method == TetContactSettings::Method::NodePenetration) buildNodeCandidates(bodies);
  stats_.broadSeconds += secondsSince(t0);
}

void TetContact::addForces(std::span<const Body> bodies, double, sim::NodeForces& force) {
  ++stats_.steps;
  bool changed = boundary_.size() != bodies.size();
  for (std::size_t b = 0; !changed && b < bodies.size(); ++b)
    changed = bodies[b].mesh.elementCount() != elementCount_[b] || bodies[b].mesh.nodeCount() != nodeCount_[b];
  std::vector<CandidatePair> previous;
  std::vector<double> previousAllowance;
  std::vector<GapCertificate> previousCertificate;
  bool listChanged = false;
  auto snapshot = [&] {
    if (listChanged) return;
    listChanged = true;
    previous = pairs_;
    previousAllowance = allowance_;
    previousCertificate = certificate_;
  };
  if (boundary_.size() != bodies.size()) {  // other bodies: no certificate applies
    nodesSeen_.clear();
    certificate_.clear();
    paths_.clear();
  }
  if (changed) {
    snapshot();
    if (!boundary_.empty()) ++stats_.meshChanges;
    if (boundary_.size() != bodies.size() || !patchAfterMeshChange(bodies)) refreshBoundaries(bodies);
  }
  bool rebuilt = false;
  if (!pairsValid_ || movedBeyondMargin(bodies)) {
    snapshot();
    rebuildPairs(bodies);
    rebuilt = true;
  }
  if (listChanged || allowance_.size() != pairs_.size()) {
    carryAllowances(bodies, previous, previousAllowance);
    // Certificates of the pairs kept after a patch (both lists sorted; a rebuild moved the
    // reference they count from); dropStaleCertificates then drops those whose elements
    // changed.
    std::vector<GapCertificate> next(pairs_.size());
    for (std::size_t i = 0, j = 0; !rebuilt && i < pairs_.size() && j < previous.size();) {
      if (previous[j] < pairs_[i]) {
        ++j;
      } else if (pairs_[i] < previous[j]) {
        ++i;
      } else {
        if (j < previousCertificate.size()) next[i] = previousCertificate[j];
        ++i;
        ++j;
      }
    }
    certificate_.swap(next);
    separation_.assign(pairs_.size(), kSeparatedByBoxes);
  }

  for (const Body& body : bodies) stiffnessOf(body);  // fill the cache before the parallel reads
  if (settings_.method == TetContactSettings::Method::NodePenetration)
    nodePenetrationForces(bodies, force);
  else
    overlapForces(bodies, force);
}

void TetContact::carryAllowances(std::span<const Body> bodies, const std::vector<CandidatePair>& previous,
                                 const std::vector<double>& previousAllowance) {
  std::vector<double> next(pairs_.size(), 0.0);
  tbb::parallel_for(std::size_t(0), pairs_.size(), [&](std::size_t i) {
    const CandidatePair& p = pairs_[i];
    const auto it = std::lower_bound(previous.begin(), previous.end(), p);
    if (it != previous.end() && *it == p) {
      const std::size_t j = static_cast<std::size_t>(it - previous.begin());
      next[i] = j < previousAllowance.size() ? previousAllowance[j] : 0.0;
      return;
    }
    if (p.a.body != p.b.body) return;  // distinct bodies: every overlap is penalised
    const Tet a = worldCorners(bodies[p.a.body].mesh, p.a.element);
    const Tet b = worldCorners(bodies[p.b.body].mesh, p.b.element);
    const TetIntersection inter = intersectTets(a, b);
    if (inter.relation == TetRelation::Separated) return;
    const double v = overlapMoments(inter, a, b).volume;
    if (v > 0) next[i] = v;
  });
  allowance_.swap(next);
}

void TetContact::dropStaleCertificates(std::span<const Body> bodies) {
  nodesSeen_.resize(bodies.size());
  std::vector<std::vector<uint8_t>> stale(bodies.size());
  bool any = false;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const std::vector<sim::Tet>& now = bodies[b].mesh.elements;
    std::vector<sim::Tet>& seen = nodesSeen_[b];
    if (seen == now) continue;
    stale[b].assign(now.size(), 0);
    for (std::size_t e = 0; e < now.size(); ++e)
      if (e >= seen.size() || seen[e] != now[e]) stale[b][e] = any = true;
    seen = now;
  }
  if (!any) return;
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const CandidatePair& p = pairs_[i];
    if ((!stale[p.a.body].empty() && stale[p.a.body][p.a.element]) ||
        (!stale[p.b.body].empty() && stale[p.b.body][p.b.element]))
      certificate_[i] = GapCertificate{};
  }
}

TetContact::ElementMask TetContact::elementsOf(std::span<const Body> bodies, const std::vector<std::size_t>* which) const {
  ElementMask used(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) used[b].assign(bodies[b].mesh.elementCount(), 0);
  const auto mark = [&](const CandidatePair& p) {
    used[p.a.body][p.a.element] = 1;
    used[p.b.body][p.b.element] = 1;
  };
  if (which) {
    for (std::size_t i : *which) mark(pairs_[i]);
  } else {
    for (const CandidatePair& p : pairs_) mark(p);
  }
  return used;
}

const TetContact::ElementMask& TetContact::listElements(std::span<const Body> bodies) {
  if (listElementsVersion_ != listVersion_) {
    listElements_ = elementsOf(bodies, nullptr);
    listElementsVersion_ = listVersion_;
  }
  return listElements_;
}

void TetContact::prepareElements(std::span<const Body> bodies, const ElementMask& used,
                                 PreparedElements& prepared) const {
  prepared.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    prepared[b].resize(m.elementCount());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.elementCount(), kChunk),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t e = r.begin(); e != r.end(); ++e)
                          if (used[b][e]) prepared[b][e] = prepareTet(worldCorners(m, e));
                      });
  }
}

void TetContact::reachElements(std::span<const Body> bodies, const ElementMask& used) {
  reach_.resize(bodies.size());
  const std::vector<Vec3> noReference;  // a body without reference positions: no certificate
  const std::vector<double> noPaths;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const sim::TetMesh& m = bodies[b].mesh;
    const std::vector<Vec3>& reference = b < reference_.size() ? reference_[b] : noReference;
    const std::vector<double>& path = b < paths_.bodies() ? paths_.of(b) : noPaths;
    reach_[b].resize(m.elementCount());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, m.elementCount(), kChunk),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t e = r.begin(); e != r.end(); ++e)
                          if (used[b][e]) reach_[b][e] = elementReach(m.world, reference, m.elements[e], path);
                      });
  }
}

double TetContact::buildPatch(std::span<const Body> bodies, const PreparedElements& prepared,
                              const CandidatePair& p, double allowed, std::int8_t& separation,
                              ContactPatch& patch) const {
  const sim::TetMesh& ma = bodies[p.a.body].mesh;
  const sim::TetMesh& mb = bodies[p.b.body].mesh;
  const PreparedTet& pa = prepared[p.a.body][p.a.element];
  const PreparedTet& pb = prepared[p.b.body][p.b.element];
  patch.volume = 0;
  // What separated the pair on the last step most often still does; the box test
  // otherwise (intersectTets's first), without building a result.
  if (separatedBy(pa, pb, separation == kNotSeparated ? kSeparatedByBoxes : separation)) return 0;
  // A pair apart on the last step (or new) tries the edge axes before it is clipped: most
  // pairs no face plane separates are apart along one (collide/tet_intersection.hpp).
  const TetIntersection inter =
      intersectTets(pa, pb, separation == kNotSeparated ? EdgeAxes::Skip : EdgeAxes::Try);
  separation = inter.separation;
  if (inter.relation == TetRelation::Separated) return 0;
  const Tet& a = pa.world;
  const Tet& b = pb.world;
  double volume;
  Vec3 centroid;
  if (potential()) {
    // Volume, centroid and dV/dx from one walk over the polygons (the same bits as
    // overlapMoments and overlapGradient); no gradient within the allowance.
    OverlapVolumeGradient o = overlapVolumeGradient(inter, a, b, allowed);
    volume = o.volume;
    if (!(volume > 0)) return 0;
    if (!(volume - allowed > 0)) return volume;  // within its allowance
    centroid = o.centroid;
    patch.dV = o.gradient;
  } else {
    const TetOverlap o = overlapMoments(inter, a, b);
    volume = o.volume;
    if (!(volume > 0)) return 0;
    if (!(volume - allowed > 0)) return volume;  // within its allowance
    centroid = o.centroid;
    // The normal from the two bodies' surfaces; failing that (no surface face inside
    // the other tet, or opposite faces cancelling), from all faces.
    Vec3 n = surfaceAreaNormal(inter, b, boundary_[p.a.body].faceMask[p.a.element],
                               boundary_[p.b.body].faceMask[p.b.element]);
    double area = n.norm();
    if (area > 1e-9 * o.surface_area) {
      n /= area;
    } else {
      n = separatingDirection(o, a, b);
      area = (0.5 * (o.area_normal_b - o.area_normal_a)).norm();
    }
    if (n.squaredNorm() == 0) return volume;
    patch.normal = n;
    patch.area = area;
  }
  patch.volume = volume - allowed;  // penalised overlap
  const sim::Tet& ta = ma.elements[p.a.element];
  const sim::Tet& tb = mb.elements[p.b.element];
  // The weights of the centroid's point force (the paper law, friction) and of the
  // restitution damper's point (overlapForces). Until 2026-12-24 the potential law without
  // friction skipped them, which left the damper's point at the world's origin.
  // The damper alone needs only the first side's (its point on a); friction and the
  // paper law need both.
  const bool both = !potential() || settings_.friction > 0;
  if (both || restitution_.active()) {
    const Eigen::Vector4d wa = barycentricCoordinates(a, centroid);
    for (int j = 0; j < 4; ++j) patch.weight[j] = wa[j];
  }
  if (both) {
    const Eigen::Vector4d wb = barycentricCoordinates(b, centroid);
    for (int j = 0; j < 4; ++j) patch.weight[4 + j] = wb[j];
  }
  for (int j = 0; j < 4; ++j) {
    patch.velocity[j] = ma.velocity[ta[j]];
    patch.velocity[4 + j] = mb.velocity[tb[j]];
    patch.inverseMass[j] = ma.fixed[ta[j]] ? 0.0 : 1.0 / ma.mass[ta[j]];
    patch.inverseMass[4 + j] = mb.fixed[tb[j]] ? 0.0 : 1.0 / mb.mass[tb[j]];
  }
  return volume;
}

double TetContact::potentialEnergy(std::span<const Body> bodies) const {
  // At the current positions (the world's elastic energy is too), with the allowances of
  // the last addForces; per-chunk sums added in chunk order: the same bits for any
  // thread count.
  if (!pairsValid_ || allowance_.size() != pairs_.size() || settings_.method != TetContactSettings::Method::OverlapVolume)
    return energy_;
  if (pairs_.empty()) return 0.0;  // the sum below over no chunk
  for (const Body& body : bodies) stiffnessOf(body);  // fill the cache before the parallel reads
  PreparedElements prepared;
  prepareElements(bodies, elementsOf(bodies, nullptr), prepared);
  const std::size_t chunks = (pairs_.size() + kChunk - 1) / kChunk;
  std::vector<double> sum(chunks, 0.0);
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    const std::size_t end = std::min(pairs_.size(), (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      ContactPatch patch;
      std::int8_t separation = i < separation_.size() ? separation_[i] : kSeparatedByBoxes;
      buildPatch(bodies, prepared, pairs_[i], allowance_[i], separation, patch);
      if (!(patch.volume > 0)) continue;
      const double k = std::min(stiffnessOf(bodies[pairs_[i].a.body]), stiffnessOf(bodies[pairs_[i].b.body]));
      sum[c] += contactResponse({settings_.law, k, 0.0, {}}, patch, 0.0).energy;
    }
  });
  double energy = 0;
  for (double e : sum) energy += e;
  return energy;
}

void TetContact::overlapForces(std::span<const Body> bodies, sim::NodeForces& force) {
  const auto t0 = Clock::now();
  if (pairs_.empty()) {
    // What the pass below leaves for no pair, without its per-element scratch. Forgetting
    // the elements seen drops no certificate: there is none, and the next list starts
    // without any.
    certificate_.clear();
    nodesSeen_.clear();
    paths_.clear();
    bodyForce_.assign(bodies.size(), Vec3::Zero());
    energy_ = 0;
    stats_.lastContacts = 0;
    stats_.narrowSeconds += secondsSince(t0);
    return;
  }
  if (certificate_.size() != pairs_.size()) certificate_.assign(pairs_.size(), GapCertificate{});
  if (!paths_.update(bodies))  // started afresh: the path bounds of the old sums are void
    for (GapCertificate& c : certificate_) c.pathThreshold = -std::numeric_limits<double>::infinity();
  dropStaleCertificates(bodies);
  if (separation_.size() != pairs_.size()) separation_.assign(pairs_.size(), kSeparatedByBoxes);
  const std::size_t chunks = (pairs_.size() + kChunk - 1) / kChunk;
  // The pairs a gap certificate shows apart first: what the test would find (no overlap,
  // the allowance shrinks to 0), with only the elements' reach; the others are listed per
  // chunk, in pair order, for the test. Only the elements of the pairs left are prepared
  // (about a third of them on wall.yaml); a prepared element is the same bits whichever
  // pairs asked for it.
  std::vector<long long> skipped(chunks, 0);
  std::vector<std::vector<std::size_t>> left(chunks);
  if (settings_.gapCertificates) reachElements(bodies, listElements(bodies));
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    const std::size_t end = std::min(pairs_.size(), (c + 1) * kChunk);
    std::vector<std::size_t>& mine = left[c];
    mine.reserve(end - c * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      const CandidatePair& p = pairs_[i];
      if (!settings_.gapCertificates ||
          !stillApart(certificate_[i], reach_[p.a.body][p.a.element], reach_[p.b.body][p.b.element])) {
        mine.push_back(i);
        continue;
      }
      if (allowance_[i] > 0) allowance_[i] = 0;  // min(allowance, 0); allowances are never negative
      ++skipped[c];
    }
  });
  std::vector<std::size_t> tested;
  std::size_t testedCount = 0;
  for (const auto& mine : left) testedCount += mine.size();
  tested.reserve(testedCount);
  for (const auto& mine : left) tested.insert(tested.end(), mine.begin(), mine.end());
  const ElementMask testedElements = elementsOf(bodies, &tested);
  prepareElements(bodies, testedElements, prepared_);
  if (!settings_.gapCertificates) reachElements(bodies, testedElements);  // for the certificates made
  const std::size_t testChunks = (tested.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<Contact>> found(testChunks);
  const FrictionSettings friction{settings_.friction, settings_.frictionVelocity};
  // The shared cap numbers the nodes of all bodies one after the other.
  std::vector<std::size_t> firstNode(bodies.size() + 1, 0);
  for (std::size_t b = 0; b < bodies.size(); ++b) firstNode[b + 1] = firstNode[b] + bodies[b].mesh.nodeCount();
  tbb::parallel_for(std::size_t(0), testChunks, [&](std::size_t c) {
    const std::size_t end = std::min(tested.size(), (c + 1) * kChunk);
    for (std::size_t t = c * kChunk; t < end; ++t) {
      const std::size_t i = tested[t];
      const CandidatePair& p = pairs_[i];
      const Body& ba = bodies[p.a.body];
      const Body& bb = bodies[p.b.body];
      const ElementReach& ra = reach_[p.a.body][p.a.element];
      const ElementReach& rb = reach_[p.b.body][p.b.element];
      // The allowance shrinks to the overlap now (0 when apart); each pair is its own
      // slot, so the parallel writes do not meet.
      ContactPatch patch;
      const double overlap = buildPatch(bodies, prepared_, p, allowance_[i], separation_[i], patch);
      allowance_[i] = std::min(allowance_[i], overlap);
      if (!(overlap > 0)) {
        // Apart (or touching): the room the box test and the test that separated it
        // leave, for the steps to come.
        const PreparedTet& pa = prepared_[p.a.body][p.a.element];
        const PreparedTet& pb = prepared_[p.b.body][p.b.element];
        const double gap = std::max(separationGap(pa, pb, kSeparatedByBoxes), separationGap(pa, pb, separation_[i]));
        const double length = (pa.hi.cwiseMax(pb.hi) - pa.lo.cwiseMin(pb.lo)).maxCoeff();
        certificate_[i] = certify(gap, length, ra, rb);
      } else {
        certificate_[i] = GapCertificate{};
      }
      if (!(patch.volume > 0)) continue;
      const double za = impedance(ba), zb = impedance(bb);
      const double z = za + zb > 0 ? settings_.damping * za * zb / (za + zb) : 0.0;
      const double k = std::min(stiffnessOf(ba), stiffnessOf(bb));
      const ContactResponse r = contactResponse({settings_.law, k, z, friction}, patch, step_);
      Contact contact{i, r.force, r.energy, Vec3::Zero(), Vec3::Zero(), 0.0, StickPatch{}, r.friction};
      if (r.frictionGain > 0) {
        StickPatch& stick = contact.stick;
        stick.count = 8;
        for (int j = 0; j < 4; ++j) {
          stick.node[j] = firstNode[p.a.body] + static_cast<std::size_t>(ba.mesh.elements[p.a.element][j]);
          stick.node[4 + j] = firstNode[p.b.body] + static_cast<std::size_t>(bb.mesh.elements[p.b.element][j]);
        }
        for (int j = 0; j < 8; ++j) {
          stick.weight[j] = j < 4 ? patch.weight[j] : -patch.weight[j];
          stick.inverseMass[j] = patch.inverseMass[j];
        }
        stick.gain = r.frictionGain;
      }
      if (restitution_.active()) {  // what the pair damper needs (restitution.hpp)
        const PatchSpring spring = patchSpring(patch, settings_.law);
        contact.push = r.normalForce * spring.normal;
        contact.spring = k * spring.perStiffness;
        for (int j = 0; j < 4; ++j)
          contact.point += patch.weight[j] * ba.mesh.world[ba.mesh.elements[p.a.element][j]];
      }
      found[c].push_back(contact);
    }
  });

  // The friction's cap over the pairs that share a node (shared_stick_cap.hpp), in pair order.
  if (friction.coefficient > 0 && step_ > 0)
    stickCap_.cap(firstNode.back(), step_, [&](auto&& visit) {
      for (auto& chunk : found)
        for (Contact& ct : chunk) visit(ct.stick, ct.friction, ct.force);
    });
  // The gather, in pair order.
  bodyForce_.assign(bodies.size(), Vec3::Zero());
  energy_ = 0;
  std::size_t contacts = 0;
  const bool restitution = restitution_.active() && step_ > 0;
  if (restitution) restitution_.begin(bodies);
  for (const auto& chunk : found)
    for (const Contact& ct : chunk) {
      const CandidatePair& p = pairs_[ct.pair];
      const sim::TetMesh& ma = bodies[p.a.body].mesh;
      const sim::TetMesh& mb = bodies[p.b.body].mesh;
      if (restitution)
        restitution_.add(p.a.body, ma.elements[p.a.element][0], p.b.body, mb.elements[p.b.element][0], ct.push, ct.point,
                         ct.spring);
      for (int j = 0; j < 4; ++j) {
        force[p.a.body][ma.elements[p.a.element][j]] += ct.force[j];
        force[p.b.body][mb.elements[p.b.element][j]] += ct.force[4 + j];
        bodyForce_[p.a.body] += ct.force[j];
        bodyForce_[p.b.body] += ct.force[4 + j];
      }
      energy_ += ct.energy;
      ++contacts;
    }
  // The damper's loads are rigid (no net force or moment over a pair): bodyForce_ is kept
  // for the law's own forces.
  if (restitution) restitution_.apply(bodies, step_, force);
  stats_.pairTests += static_cast<long long>(pairs_.size());
  stats_.contacts += static_cast<long long>(contacts);
  for (long long k : skipped) stats_.certifiedApart += k;
  stats_.lastContacts = contacts;
  stats_.narrowSeconds += secondsSince(t0);
}

void TetContact::addNodeOmegaSq(const Body& body, std::vector<double>& nodeOmegaSq) const {
  // Paper law: twice the ground's, since the other side's nodes move too (Gershgorin row
  // sums, see maxSectionPerNodeMass), with the pair's k no larger than this body's.
  const double k = (potential() ? kPotentialHessianMargin : 2.0) * stiffnessOf(body);
  const std::vector<double> row = potential() ? potentialRowPerNodeMass(body.mesh) : sectionPerNodeMass(body.mesh);
  for (std::size_t n = 0; n < row.size(); ++n) nodeOmegaSq[n] += k * row[n];
}

bool TetContact::markNodesInReach(std::span<const Body> bodies, std::size_t b, double,
                                  std::vector<std::uint8_t>& mark) const {
  // The nodes of the elements in a candidate pair: every pair that can overlap while no
  // node has moved farther than the margin from where the list was found (addForces
  // finds a new list then, and before it this cannot tell). The margin is its reach.
  if (!pairsValid_ || b >= elementsSeen_.size() || elementsSeen_.size() != bodies.size() ||
      reference_.size() != bodies.size() || bodies[b].mesh.elements != elementsSeen_[b] ||
      bodies[b].mesh.nodeCount() != reference_[b].size())
    return false;
  for (std::size_t o = 0; o < bodies.size(); ++o)
    if (bodies[o].mesh.nodeCount() != reference_[o].size()) return false;
  if (movedBeyondMargin(bodies)) return false;
  if (reachNodesVersion_ != listVersion_ || reachNodes_.size() != bodies.size()) {
    reachNodes_.assign(bodies.size(), {});
    for (std::size_t o = 0; o < bodies.size(); ++o) reachNodes_[o].assign(bodies[o].mesh.nodeCount(), 0);
    for (const CandidatePair& p : pairs_) {
      for (int32_t n : bodies[p.a.body].mesh.elements[p.a.element]) reachNodes_[p.a.body][n] = 1;
      for (int32_t n : bodies[p.b.body].mesh.elements[p.b.element]) reachNodes_[p.b.body][n] = 1;
    }
    reachNodesVersion_ = listVersion_;
  }
  mark = reachNodes_[b];
  return true;
}

double TetContact::dampingRateBound(const Body& body) const {
  if (potential()) return 0;  // the law caps the damping per pair: contact_law.hpp
  // The pair's Z = Za Zb / (Za + Zb) is below this body's rho c.
  return 2 * settings_.damping * impedance(body) * maxSectionPerNodeMass(body.mesh);
}

}  // namespace fracture::collide
