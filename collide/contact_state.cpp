// Checkpoint state of the contact forces (ExternalForce::saveState / loadState). What
// each keeps is what carries over between steps and changes later bits:
//  - the automatic stiffness per body, fixed from the mesh first seen (a fractured mesh
//    would give another value), stored by body index;
//  - the step last begun (the caps'; beginStep sets it again before the next step);
//  - RigidContact: the pose and rigid-body state, the reaction of the last addForces
//    (a dynamic obstacle integrates it in advance), the injected work, and the reach of
//    the mesh-distance structure, which was fixed from the meshes at the first step;
//  - ObstacleContact: the largest step (its stiffness follows from it) and the last
//    begun, the injected work and the energy and power of the last addForces;
//  - TetContact: the margin, the candidate pairs and the node positions they were found
//    at (rebuilding them at resume would move the next rebuild to another step), the
//    element and node counts the boundary was built for.
// Boundaries and area normals are recomputed from the restored meshes (the same
// arithmetic on the same mesh); FCL's trees start afresh, which gives the same sorted
// pair set. Statistics and timings restart at zero.
#include "collide/ground_contact.hpp"
#include "collide/obstacle_contact.hpp"
#include "collide/rigid_contact.hpp"
#include "collide/tet_contact.hpp"
#include "sim/state_archive.hpp"

namespace fracture::collide {

using sim::Body;
using sim::StateReader;
using sim::StateWriter;

namespace {

static_assert(sizeof(CandidatePair) == 4 * sizeof(int32_t));

template <class Lookup>
void saveStiffness(StateWriter& out, std::span<const Body> bodies, Lookup find) {
  for (const Body& b : bodies) {
    const double* k = find(&b);
    out.value<std::uint8_t>(k != nullptr);
    out.value(k ? *k : 0.0);
  }
}

// Calls set(body index, k) for each body that had one.
template <class Set>
void loadStiffness(StateReader& in, std::size_t bodies, Set set) {
  for (std::size_t b = 0; b < bodies; ++b) {
    const bool has = in.value<std::uint8_t>() != 0;
    const double k = in.value<double>();
    if (has) set(b, k);
  }
}

void saveVec(const Vec3& v, StateWriter& out) { out.raw(v.data(), 3 * sizeof(double)); }
void loadVec(Vec3& v, StateReader& in) { in.raw(v.data(), 3 * sizeof(double)); }

void savePose(const RigidPose& p, StateWriter& out) {
  saveVec(p.position, out);
  out.raw(p.orientation.coeffs().data(), 4 * sizeof(double));
  saveVec(p.velocity, out);
  saveVec(p.angularVelocity, out);
}

void loadPose(RigidPose& p, StateReader& in) {
  loadVec(p.position, in);
  in.raw(p.orientation.coeffs().data(), 4 * sizeof(double));
  loadVec(p.velocity, in);
  loadVec(p.angularVelocity, in);
}

}  // namespace

void GroundContact::saveState(StateWriter& out, std::span<const Body> bodies) const {
  saveStiffness(out, bodies, [&](const Body* b) -> const double* {
    const auto it = stiffness_.find(b);
    return it == stiffness_.end() ? nullptr : &it->second;
  });
  out.value(step_);
}

void GroundContact::loadState(StateReader& in, std::span<const Body> bodies) {
  stiffness_.clear();
  loadStiffness(in, bodies.size(), [&](std::size_t b, double k) { stiffness_[&bodies[b]] = k; });
  in.value(step_);
}

void RigidContact::saveState(StateWriter& out, std::span<const Body> bodies) const {
  savePose(pose_, out);
  savePose(body_.pose, out);
  out.value(body_.mass);
  out.raw(body_.inertiaBody.data(), 9 * sizeof(double));
  saveVec(body_.spin, out);
  out.value(time_);
  saveStiffness(out, bodies, [&](const Body* b) -> const double* {
    for (const auto& [p, k] : stiffness_)
      if (p == b) return &k;
    return nullptr;
  });
  saveVec(force_, out);
  saveVec(torque_, out);
  out.value(power_);
  out.value(injected_);
  out.value(energy_);
  out.value(step_);
  out.value(distance_ ? distance_->reach() : -1.0);
  // The node offsets: what the last pass saw of each body's boundary, and the offsets
  // (a resumed run's next pass must see a remesh made before the checkpoint as entering).
  out.value<std::uint64_t>(knownBoundary_.size());
  for (std::size_t b = 0; b < knownBoundary_.size(); ++b) {
    out.array(knownBoundary_[b]);
    out.array(offset_[b]);
  }
}

void RigidContact::loadState(StateReader& in, std::span<const Body> bodies) {
  loadPose(pose_, in);
  loadPose(body_.pose, in);
  in.value(body_.mass);
  in.raw(body_.inertiaBody.data(), 9 * sizeof(double));
  loadVec(body_.spin, in);
  in.value(time_);
  stiffness_.clear();
  loadStiffness(in, bodies.size(), [&](std::size_t b, double k) { stiffness_.emplace_back(&bodies[b], k); });
  loadVec(force_, in);
  loadVec(torque_, in);
  in.value(power_);
  in.value(injected_);
  in.value(energy_);
  in.value(step_);
  const double reach = in.value<double>();
  distance_.reset();
  if (reach >= 0) {
    in.expect(settings_.shape.type == RigidShape::Type::Mesh && settings_.shape.surface != nullptr,
              "obstacle '" + settings_.name + "' is not a mesh in this scene");
    const TriangleSurfaceShape& s = *settings_.shape.surface;
    distance_ = std::make_unique<TriangleMeshDistance>(s.vertices, s.triangles, reach);
  }
  const auto known = in.value<std::uint64_t>();
  in.expect(known <= bodies.size(), "obstacle '" + settings_.name + "' saw more bodies than the scene has");
  knownBoundary_.assign(known, {});
  offset_.assign(known, {});
  for (std::size_t b = 0; b < known; ++b) {
    in.array(knownBoundary_[b]);
    in.array(offset_[b]);
    in.expect(knownBoundary_[b].size() == offset_[b].size() && offset_[b].size() <= bodies[b].mesh.nodeCount(),
              "obstacle '" + settings_.name + "': node offsets do not match body '" + bodies[b].name + "'");
  }
  entering_.clear();
  boundary_.clear();  // recomputed from the restored meshes at the next addForces
  elementCount_.clear();
  nodeCount_.clear();
  areaNormal_.clear();
}

void TetContact::saveState(StateWriter& out, std::span<const Body> bodies) const {
  saveStiffness(out, bodies, [&](const Body* b) -> const double* {
    const auto it = stiffness_.find(b);
    return it == stiffness_.end() ? nullptr : &it->second;
  });
  out.value(margin_);
  out.value(step_);
  out.value(energy_);
  out.array(bodyForce_);
  out.array(elementCount_);
  out.array(nodeCount_);
  out.value<std::uint8_t>(pairsValid_);
  out.array(pairs_);
  out.array(allowance_);
  out.value<std::uint64_t>(reference_.size());
  for (const auto& r : reference_) out.array(r);
  // What patchAfterMeshChange compares the meshes with, and which elements the trees
  // hold: with them the resumed run patches its list exactly as the uninterrupted one.
  out.value<std::uint64_t>(elementsSeen_.size());
  for (const auto& e : elementsSeen_) out.array(e);
  out.value<std::uint64_t>(input_.elements.size());
  for (const auto& e : input_.elements) out.array(e);
  out.array(fragmentCount_);
}

void TetContact::loadState(StateReader& in, std::span<const Body> bodies) {
  stiffness_.clear();
  loadStiffness(in, bodies.size(), [&](std::size_t b, double k) { stiffness_[&bodies[b]] = k; });
  in.value(margin_);
  in.value(step_);
  in.value(energy_);
  in.array(bodyForce_);
  std::vector<std::size_t> elements, nodes;
  in.array(elements);
  in.array(nodes);
  const bool valid = in.value<std::uint8_t>() != 0;
  std::vector<CandidatePair> pairs;
  in.array(pairs);
  std::vector<double> allowance;
  in.array(allowance);
  in.expect(allowance.size() == pairs.size() || allowance.empty(), "tet contact allowances do not match the pairs");
  for (double v : allowance) in.expect(std::isfinite(v) && v >= 0, "a tet contact allowance is not a volume");
  const std::uint64_t references = in.value<std::uint64_t>();
  in.expect(references <= bodies.size(), "more reference position sets than bodies");
  std::vector<std::vector<Vec3>> reference(references);
  for (auto& r : reference) in.array(r);
  const std::uint64_t seenCount = in.value<std::uint64_t>();
  in.expect(seenCount <= bodies.size(), "more element lists than bodies");
  std::vector<std::vector<sim::Tet>> seen(seenCount);
  for (auto& e : seen) in.array(e);
  const std::uint64_t partCount = in.value<std::uint64_t>();
  in.expect(partCount <= bodies.size(), "more contact element lists than bodies");
  std::vector<std::vector<int32_t>> taking(partCount);
  for (auto& e : taking) in.array(e);
  std::vector<std::size_t> fragmentCount;
  in.array(fragmentCount);

  in.expect(elements.size() == nodes.size() && (elements.empty() || elements.size() == bodies.size()),
            "tet contact counts do not match the bodies");
  // The boundary (and the broad phase's input) of the restored meshes. When the counts
  // it was built for differ from the meshes' (a remesh in the step just before the
  // checkpoint), the next addForces sees that and rebuilds, as it would have.
  boundary_.clear();
  if (!elements.empty()) refreshBoundaries(bodies);
  elementCount_ = std::move(elements);
  nodeCount_ = std::move(nodes);
  bool current = !elementCount_.empty();
  for (std::size_t b = 0; current && b < bodies.size(); ++b)
    current = elementCount_[b] == bodies[b].mesh.elementCount() && nodeCount_[b] == bodies[b].mesh.nodeCount();
  if (valid && current) {
    in.expect(reference.size() == bodies.size(), "tet contact reference positions do not match the bodies");
    for (std::size_t b = 0; b < bodies.size(); ++b)
      in.expect(reference[b].size() == bodies[b].mesh.nodeCount(), "tet contact reference positions do not match");
    for (const CandidatePair& p : pairs)
      in.expect(p.a.body >= 0 && p.b.body >= 0 && std::size_t(p.a.body) < bodies.size() &&
                    std::size_t(p.b.body) < bodies.size() && p.a.element >= 0 && p.b.element >= 0 &&
                    std::size_t(p.a.element) < bodies[p.a.body].mesh.elementCount() &&
                    std::size_t(p.b.element) < bodies[p.b.body].mesh.elementCount(),
                "a tet contact pair names an element that does not exist");
  }
  const bool restorable = valid && !elementCount_.empty() && reference.size() == bodies.size() &&
                          seen.size() == bodies.size() && taking.size() == bodies.size() &&
                          fragmentCount.size() == bodies.size();
  if (valid && !elementCount_.empty()) {
    in.expect(restorable, "tet contact element lists do not match the bodies");
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      in.expect(seen[b].size() == elementCount_[b] && reference[b].size() == nodeCount_[b],
                "tet contact element lists do not match their counts");
      for (const sim::Tet& t : seen[b])
        for (int32_t n : t) in.expect(n >= 0 && std::size_t(n) < reference[b].size(), "a tet contact element names a node that does not exist");
      for (int32_t e : taking[b]) in.expect(e >= 0 && std::size_t(e) < seen[b].size(), "a tet contact element id does not exist");
    }
  }
  pairs_ = std::move(pairs);
  ++listVersion_;
  allowance_ = std::move(allowance);
  reference_ = std::move(reference);
  // Gap certificates only save work: the restored run starts without any (the same bits).
  certificate_.clear();
  nodesSeen_.clear();
  paths_.clear();
  pairsValid_ = valid;
  treesDeferred_ = false;
  if (restorable) {
    // The trees as the uninterrupted run has them: the elements taking part, boxed about
    // their reference positions.
    elementsSeen_ = std::move(seen);
    input_.elements = std::move(taking);
    fragmentCount_ = std::move(fragmentCount);
    broad_.build(input_, margin_, elementsSeen_, reference_);
  }
  nodeCandidates_.clear();
  if (valid && current && settings_.method == TetContactSettings::Method::NodePenetration) buildNodeCandidates(bodies);
  stats_ = TetContactStatistics{};
  stats_.candidatePairs = pairs_.size();
}

void ObstacleContact::saveState(StateWriter& out, std::span<const Body>) const {
  out.value(largestStep_);
  out.value(step_);
  out.value(injected_);
  out.value(energy_);
  out.value(power_);
}

void ObstacleContact::loadState(StateReader& in, std::span<const Body>) {
  in.value(largestStep_);
  in.value(step_);
  in.value(injected_);
  in.value(energy_);
  in.value(power_);
}

}  // namespace fracture::collide
