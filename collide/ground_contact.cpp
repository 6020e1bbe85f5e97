#include "collide/ground_contact.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "collide/contact_bounds.hpp"
#include "collide/halfspace_overlap.hpp"
#include "sim/task_grain.hpp"

namespace fracture::collide {

using sim::Body;
using sim::Vec3;

namespace {

// The element's corner farthest into the ground, as its height along the normal.
double lowestCorner(const sim::TetMesh& m, const sim::Tet& t, const GroundSettings& s) {
  return std::min({s.normal.dot(m.world[t[0]]), s.normal.dot(m.world[t[1]]), s.normal.dot(m.world[t[2]]),
                   s.normal.dot(m.world[t[3]])});
}

// Calls fn(e, x, overlap) for every element of the body with volume below the plane.
template <class Fn>
void forEachPenetrating(const Body& body, const GroundSettings& s, Fn fn) {
  const sim::TetMesh& m = body.mesh;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const sim::Tet& t = m.elements[e];
    const double lowest = lowestCorner(m, t, s);
    if (lowest >= s.offset) continue;
    const Tet x = worldCorners(m, e);
    const TetHalfSpaceOverlap o = halfSpaceOverlap(x, s.normal, s.offset);
    if (o.volume > 0) fn(e, x, o);
  }
}

}  // namespace

double GroundContact::stiffnessFor(const Body& body) const {
  if (settings_.stiffness > 0) return settings_.stiffness;
  if (auto it = stiffness_.find(&body); it != stiffness_.end()) return it->second;
  return stiffness_[&body] = automaticStiffness(body);  // N/m^3 under both laws
}

void GroundContact::addForces(std::span<const Body> bodies, double, sim::NodeForces& force) {
  // Elements in parallel, in fixed chunks whose results are gathered in element order:
  // the same sums for any thread count.
  struct Push {
    std::size_t element;
    std::array<Vec3, 8> f;
    double normalForce;  // N, the law's f_n
    Vec3 point;          // the overlap's centroid
    double section;      // the overlap's section by the plane, m^2
    StickPatch stick;    // the friction as the shared cap sees it
    Vec3 friction;       // the law's f_t at the centroid, N
  };
  // Elements a task takes (sim/task_grain.hpp); the pushes are gathered in element order
  // whatever the chunks.
  const std::size_t chunkSize = sim::elementsPerTask();
  const FrictionSettings friction{settings_.friction, settings_.frictionVelocity};
  const GroundSettings& s = settings_;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    const ContactLawSettings law{s.law, stiffnessFor(body), s.damping * impedance(body), friction};
    const sim::TetMesh& m = body.mesh;
    const std::size_t chunks = (m.elementCount() + chunkSize - 1) / chunkSize;
    std::vector<std::vector<Push>> found(chunks);
    tbb::parallel_for(std::size_t(0), chunks, [&](std::size_t c) {
      const std::size_t end = std::min(m.elementCount(), (c + 1) * chunkSize);
      for (std::size_t e = c * chunkSize; e < end; ++e) {
        const sim::Tet& t = m.elements[e];
        const double lowest = lowestCorner(m, t, s);
        if (lowest >= s.offset) continue;
        const Tet x = worldCorners(m, e);
        const bool potential = s.law == ContactLaw::Potential;
        // The potential law's three terms from one clip; the paper law needs the overlap only.
        const HalfSpaceContact terms = potential ? halfSpaceContact(x, s.normal, s.offset) : HalfSpaceContact{};
        const TetHalfSpaceOverlap o = potential ? terms.overlap : halfSpaceOverlap(x, s.normal, s.offset);
        if (!(o.volume > 0)) continue;
        ContactPatch patch;
        patch.count = 4;
        patch.volume = o.volume;
        if (potential) {
          patch.dV = terms.volumeGradient;
          patch.hydrostatic = true;
          patch.pressure = terms.potential;
        }
        patch.normal = s.normal;
        patch.area = o.cross_section;
        // Barycentric weights of the centroid: sum w = 1 and sum w x_i = c, so the
        // friction's node forces have its net force and moment.
        const Eigen::Vector4d w = barycentricCoordinates(x, o.centroid);
        for (int i = 0; i < 4; ++i) {
          patch.weight[i] = w[i];
          patch.velocity[i] = m.velocity[t[i]];
          patch.inverseMass[i] = m.fixed[t[i]] ? 0.0 : 1.0 / m.mass[t[i]];
        }
        const ContactResponse r = contactResponse(law, patch, step_);
        StickPatch stick;
        stick.count = 4;
        for (int i = 0; i < 4; ++i) {
          stick.node[i] = static_cast<std::size_t>(t[i]);
          stick.weight[i] = w[i];
          stick.inverseMass[i] = patch.inverseMass[i];
        }
        stick.gain = r.frictionGain;
        found[c].push_back({e, r.force, r.normalForce, o.centroid, o.cross_section, stick, r.friction});
      }
    });
    // The friction's cap over the elements that share a node (shared_stick_cap.hpp).
    if (friction.coefficient > 0 && step_ > 0)
      stickCap_.cap(m.nodeCount(), step_, [&](auto&& visit) {
        for (auto& chunk : found)
          for (Push& p : chunk) visit(p.stick, p.friction, p.f);
      });
    // One gather per fragment, and one pass for the fragments' rigid motions, serve both
    // the restitution damper and the rolling resistance: the damper's node forces do not
    // move the mesh, so the couple's motions are the damper's, bit for bit.
    const bool gather = restitution_.active() || rolling_.active();
    if (gather) contacts_.begin(body);
    for (const auto& chunk : found)
      for (const Push& p : chunk) {
        const sim::Tet& t = m.elements[p.element];
        for (int i = 0; i < 4; ++i) force[b][t[i]] += p.f[i];
        if (gather) contacts_.add(t[0], p.normalForce * s.normal, p.point, p.section);
      }
    if (!gather || !(step_ > 0)) continue;
    const std::vector<FragmentMotion> motion = contacts_.motions(m);
    restitution_.apply(body, contacts_, motion, law.stiffness, step_, force[b]);
    rolling_.apply(body, contacts_, motion, step_, force[b]);
  }
}

void GroundContact::addForceDifferential(std::span<const Body> bodies, double, const sim::NodeForces& dx,
                                         const sim::NodeForces&, sim::NodeForces& df) {
  // dF = k A (n . dc) n with dc the centroid's motion: the paper law's, and the leading
  // part of the hydrostatic potential's (its force k V n moves with V); damping's and
  // friction's derivatives omitted.
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double k = stiffnessFor(bodies[b]);
    const sim::TetMesh& m = bodies[b].mesh;
    forEachPenetrating(bodies[b], settings_, [&](std::size_t e, const Tet& x, const TetHalfSpaceOverlap& o) {
      const sim::Tet& t = m.elements[e];
      const Eigen::Vector4d w = barycentricCoordinates(x, o.centroid);
      Vec3 dc = Vec3::Zero();
      for (int i = 0; i < 4; ++i) dc += w[i] * dx[b][t[i]];
      const double dfn = -k * o.cross_section * settings_.normal.dot(dc);
      for (int i = 0; i < 4; ++i) df[b][t[i]] += (w[i] * dfn) * settings_.normal;
    });
  }
}

void GroundContact::addNodeOmegaSq(const Body& body, std::vector<double>& nodeOmegaSq) const {
  // Per element, the penalty adds stiffness at most k A_section w w^T: see
  // maxSectionPerNodeMass. Potential law: the hydrostatic force's derivative is that
  // pressure gradient k over the section plus the change of the submerged faces' area
  // times k d, smaller by the depth over the element size: the margin for it.
  const double k = (settings_.law == ContactLaw::Potential ? kPotentialHessianMargin : 1.0) * stiffnessFor(body);
  const std::vector<double> section = sectionPerNodeMass(body.mesh);
  for (std::size_t n = 0; n < section.size(); ++n) nodeOmegaSq[n] += k * section[n];
}

bool GroundContact::markNodesInReach(std::span<const Body> bodies, std::size_t b, double reach,
                                     std::vector<std::uint8_t>& mark) const {
  // The elements whose lowest corner is below the plane or within reach of it (the
  // elements addForces clips, and those about to be).
  const sim::TetMesh& m = bodies[b].mesh;
  const GroundSettings& s = settings_;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const sim::Tet& t = m.elements[e];
    const double lowest = lowestCorner(m, t, s);
    if (lowest < s.offset + reach)
      for (int32_t n : t) mark[n] = 1;
  }
  return true;
}

double GroundContact::dampingRateBound(const Body& body) const {
  if (settings_.law == ContactLaw::Potential) return 0;  // capped per element: contact_law.hpp
  // c / m <= damping rho c S (maxSectionPerNodeMass)
  return settings_.damping * impedance(body) * maxSectionPerNodeMass(body.mesh);
}

double GroundContact::potentialEnergy(std::span<const Body> bodies) const {
  double u = 0;
  for (const Body& body : bodies) {
    const double k = stiffnessFor(body);
    forEachPenetrating(body, settings_, [&](std::size_t, const Tet&, const TetHalfSpaceOverlap& o) {
      if (settings_.law == ContactLaw::Potential)
        u += k * o.volume * (settings_.offset - settings_.normal.dot(o.centroid));  // k psi
      else if (o.cross_section > 0)
        u += k * o.volume * o.volume / (2 * o.cross_section);
    });
  }
  return u;
}

}  // namespace fracture::collide
