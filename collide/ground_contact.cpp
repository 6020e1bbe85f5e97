#include "collide/ground_contact.hpp"

#include <algorithm>
#include <cmath>

#include "collide/half_space_clip.hpp"

namespace fracture::collide {

using sim::Body;
using sim::Vec3;

namespace {

std::array<Vec3, 4> corners(const std::vector<Vec3>& x, const sim::Tet& t) {
  return {x[t[0]], x[t[1]], x[t[2]], x[t[3]]};
}

// Calls fn(e, overlap) for every element of the body with volume below the plane.
template <class Fn>
void forEachPenetrating(const Body& body, const GroundSettings& s, Fn fn) {
  const sim::TetMesh& m = body.mesh;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const sim::Tet& t = m.elements[e];
    const double lowest = std::min({s.normal.dot(m.world[t[0]]), s.normal.dot(m.world[t[1]]),
                                    s.normal.dot(m.world[t[2]]), s.normal.dot(m.world[t[3]])});
    if (lowest >= s.offset) continue;
    const auto x = corners(m.world, t);
    const HalfSpaceOverlap o = clipBelowPlane(x, s.normal, s.offset);
    if (o.volume > 0) fn(e, x, o);
  }
}

}  // namespace

double GroundContact::stiffnessFor(const Body& body) const {
  if (settings_.stiffness > 0) return settings_.stiffness;
  if (auto it = stiffness_.find(&body); it != stiffness_.end()) return it->second;
  const sim::TetMesh& m = body.mesh;
  double h = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e)
    h += sim::minimumAltitude(corners(m.material, m.elements[e]));
  h /= std::max<std::size_t>(1, m.elementCount());
  return stiffness_[&body] = h > 0 ? body.material.pWaveModulus() / h : 0.0;
}

void GroundContact::addForces(std::span<const Body> bodies, double, sim::NodeForces& force) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Body& body = bodies[b];
    const double k = stiffnessFor(body);
    const double impedance = settings_.damping * body.material.density * body.material.dilatationalWaveSpeed();
    const sim::TetMesh& m = body.mesh;
    forEachPenetrating(body, settings_, [&](std::size_t e, const std::array<Vec3, 4>& x, const HalfSpaceOverlap& o) {
      const sim::Tet& t = m.elements[e];
      // Barycentric weights of the centroid: sum w = 1 and sum w x_i = c, so the
      // node forces have the applied force's net force and moment.
      const auto w = barycentric(x, o.centroid);
      Vec3 vc = Vec3::Zero();
      for (int i = 0; i < 4; ++i) vc += w[i] * m.velocity[t[i]];
      const double cd = impedance * o.crossSection;
      const double fn = std::max(0.0, k * o.volume - cd * settings_.normal.dot(vc));  // never pulls
      for (int i = 0; i < 4; ++i) force[b][t[i]] += (w[i] * fn) * settings_.normal;
    });
  }
}

void GroundContact::addForceDifferential(std::span<const Body> bodies, double, const sim::NodeForces& dx,
                                         const sim::NodeForces&, sim::NodeForces& df) {
  // dF = k A (n . dc) n with dc the centroid's motion; damping's derivative omitted.
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double k = stiffnessFor(bodies[b]);
    const sim::TetMesh& m = bodies[b].mesh;
    forEachPenetrating(bodies[b], settings_, [&](std::size_t e, const std::array<Vec3, 4>& x, const HalfSpaceOverlap& o) {
      const sim::Tet& t = m.elements[e];
      const auto w = barycentric(x, o.centroid);
      Vec3 dc = Vec3::Zero();
      for (int i = 0; i < 4; ++i) dc += w[i] * dx[b][t[i]];
      const double dfn = -k * o.crossSection * settings_.normal.dot(dc);
      for (int i = 0; i < 4; ++i) df[b][t[i]] += (w[i] * dfn) * settings_.normal;
    });
  }
}

namespace {
// Largest (1.5 x largest face area) / (volume / 4) over the elements: the bound on
// section area per nodal volume used by both step bounds below (1/m).
double maxSectionPerNodeVolume(const sim::TetMesh& m) {
  double best = 0;
  for (std::size_t e = 0; e < m.elementCount(); ++e) {
    const auto x = corners(m.material, m.elements[e]);
    double area = 0;
    for (const auto& f : sim::kTetFaces) area = std::max(area, 0.5 * (x[f[1]] - x[f[0]]).cross(x[f[2]] - x[f[0]]).norm());
    best = std::max(best, 1.5 * area / (m.volume[e] / 4));
  }
  return best;
}
}  // namespace

double GroundContact::omegaSqBound(const Body& body) const {
  // Per element, the penalty adds stiffness at most k A_section w w^T (|w| <= 1) on
  // nodes of lumped mass >= rho vol / 4; A_section is taken as 1.5 times the largest
  // face area, a margin over any planar section of a tetrahedron.
  return stiffnessFor(body) * maxSectionPerNodeVolume(body.mesh) / body.material.density;
}


double GroundContact::dampingRateBound(const Body& body) const {
  // c / m <= damping rho c A / (rho vol / 4)
  return settings_.damping * body.material.dilatationalWaveSpeed() * maxSectionPerNodeVolume(body.mesh);
}

double GroundContact::potentialEnergy(std::span<const Body> bodies) const {
  double u = 0;
  for (const Body& body : bodies) {
    const double k = stiffnessFor(body);
    forEachPenetrating(body, settings_, [&](std::size_t, const std::array<Vec3, 4>&, const HalfSpaceOverlap& o) {
      if (o.crossSection > 0) u += k * o.volume * o.volume / (2 * o.crossSection);
    });
  }
  return u;
}

}  // namespace fracture::collide
