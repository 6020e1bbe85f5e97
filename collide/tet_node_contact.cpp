// TetContact's node-penetration criterion (TetContactSettings::Method::NodePenetration):
// O'Brien & Hodgins 1999 sec. 3.3, the cheaper alternative to overlap volumes.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>

#include "collide/contact_bounds.hpp"
#include "collide/contact_law.hpp"
#include "collide/node_penetration.hpp"
#include "collide/tet_contact.hpp"

namespace fracture::collide {

using sim::Body;
using sim::Vec3;

void TetContact::buildNodeCandidates(std::span<const Body> bodies) {
  nodeCandidates_.clear();
  for (const CandidatePair& p : pairs_) {
    const auto add = [&](const ElementRef& from, const ElementRef& into) {
      const MeshBoundary& bd = boundary_[from.body];
      for (int32_t n : bodies[from.body].mesh.elements[from.element])
        if (bd.nodeIndex[n] >= 0) nodeCandidates_.push_back({from.body, n, into.body, into.element});
    };
    add(p.a, p.b);
    add(p.b, p.a);
  }
  std::sort(nodeCandidates_.begin(), nodeCandidates_.end());
  nodeCandidates_.erase(std::unique(nodeCandidates_.begin(), nodeCandidates_.end()), nodeCandidates_.end());
}

void TetContact::nodePenetrationForces(std::span<const Body> bodies, sim::NodeForces& force) {
  const auto t0 = std::chrono::steady_clock::now();
  areaNormal_.resize(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) nodeAreaNormals(bodies[b].mesh, boundary_[b], areaNormal_[b]);
  struct Push {
    std::size_t candidate;
    Vec3 f;                 // on the node; -w_i f on the element's nodes
    Eigen::Vector4d w;
    double energy;
  };
  constexpr std::size_t kChunk = 1024;
  const std::size_t chunks = (nodeCandidates_.size() + kChunk - 1) / kChunk;
  std::vector<std::vector<Push>> found(chunks);
  const FrictionSettings friction{settings_.friction, settings_.frictionVelocity};
  tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
    const std::size_t end = std::min(nodeCandidates_.size(), (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      const NodeCandidate& q = nodeCandidates_[i];
      const sim::TetMesh& mn = bodies[q.nodeBody].mesh;
      const sim::TetMesh& mt = bodies[q.tetBody].mesh;
      const unsigned mask = boundary_[q.tetBody].faceMask[q.tet];
      if (mask == 0) continue;  // no surface face to push the node out through
      const Tet tet = worldCorners(mt, q.tet);
      const NodePenetration pen = nodePenetration(mn.world[q.node], tet, mask);
      if (!pen.inside || pen.face < 0) continue;
      const double area = std::max(0.0, -pen.normal.dot(areaNormal_[q.nodeBody][boundary_[q.nodeBody].nodeIndex[q.node]]));
      if (!(area > 0)) continue;
      const Body& bn = bodies[q.nodeBody];
      const Body& bt = bodies[q.tetBody];
      const double k = 0.5 * std::min(stiffnessOf(bn), stiffnessOf(bt));
      const double za = impedance(bn), zb = impedance(bt);
      const double z = za + zb > 0 ? 0.5 * settings_.damping * za * zb / (za + zb) : 0.0;
      const sim::Tet& t = mt.elements[q.tet];
      const Eigen::Vector4d& w = pen.weights;
      Vec3 vt = Vec3::Zero();
      double inverseMass = mn.fixed[q.node] ? 0.0 : 1.0 / mn.mass[q.node];
      for (int j = 0; j < 4; ++j) {
        vt += w[j] * mt.velocity[t[j]];
        if (!mt.fixed[t[j]]) inverseMass += w[j] * w[j] / mt.mass[t[j]];
      }
      const ContactLawSettings law{settings_.law, k, z, friction};
      const ContactResponse r =
          nodePressure(law, pen.depth, area, pen.normal, mn.velocity[q.node] - vt, inverseMass, step_);
      found[c].push_back({i, r.force[0], w, r.energy});
    }
  });
  bodyForce_.assign(bodies.size(), Vec3::Zero());
  energy_ = 0;
  std::size_t contacts = 0;
  for (const auto& chunk : found)
    for (const Push& p : chunk) {
      const NodeCandidate& q = nodeCandidates_[p.candidate];
      force[q.nodeBody][q.node] += p.f;
      const sim::Tet& t = bodies[q.tetBody].mesh.elements[q.tet];
      for (int j = 0; j < 4; ++j) force[q.tetBody][t[j]] -= p.w[j] * p.f;
      bodyForce_[q.nodeBody] += p.f;
      bodyForce_[q.tetBody] -= p.f;
      energy_ += p.energy;
      ++contacts;
    }
  stats_.pairTests += static_cast<long long>(nodeCandidates_.size());
  stats_.contacts += static_cast<long long>(contacts);
  stats_.lastContacts = contacts;
  stats_.narrowSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace fracture::collide
