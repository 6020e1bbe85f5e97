#include "collide/restitution.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "sim/fragments.hpp"

namespace fracture::collide {

using sim::Vec3;

double restitutionOfDampingRatio(double zeta) {
  if (!(zeta > 0)) return 1;
  if (std::isinf(zeta)) return 0;
  const double d = 1 - zeta * zeta;
  // arccos(zeta) / sqrt(1 - zeta^2), continued through zeta = 1 (limit 1) as
  // arccosh(zeta) / sqrt(zeta^2 - 1); near 1 both sides are 1 + (1 - zeta) / 3 + ...
  double t;
  if (std::abs(d) < 1e-8)
    t = 1 + (1 - zeta) / 3;
  else if (d > 0)
    t = std::acos(zeta) / std::sqrt(d);
  else
    t = std::acosh(zeta) / std::sqrt(-d);
  return std::exp(-zeta * t);
}

double dampingRatioForRestitution(double restitution) {
  if (!(restitution < 1)) return 0;
  if (!(restitution > 0)) return std::numeric_limits<double>::infinity();
  // e(zeta) falls from 1 at 0 towards 0 as 1 / (2 zeta): bisect in log zeta.
  double lo = 1e-12, hi = 1e12;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (restitutionOfDampingRatio(mid) > restitution ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

Restitution::Restitution(double restitution) : zeta_(dampingRatioForRestitution(restitution)) {}

const Restitution::Labels& Restitution::labelsFor(const sim::Body& body) {
  const sim::TetMesh& m = body.mesh;
  Labels& l = labels_[&body];
  if (l.version == m.version && l.nodes == m.nodeCount() && l.elements == m.elementCount()) return l;
  std::vector<int32_t> elementFragment;
  l.count = static_cast<int32_t>(sim::fragments(m, &elementFragment).size());
  l.nodeFragment.assign(m.nodeCount(), -1);
  for (std::size_t e = 0; e < m.elementCount(); ++e)
    for (int32_t n : m.elements[e]) l.nodeFragment[n] = elementFragment[e];
  l.version = m.version;
  l.nodes = m.nodeCount();
  l.elements = m.elementCount();
  return l;
}

void Restitution::begin(const sim::Body& body) {
  current_ = &labelsFor(body);
  loads_.assign(current_->count, Load{});
}

void Restitution::add(int32_t node, const Vec3& normal_force, const Vec3& point, double section,
                      const Vec3& surface_velocity) {
  const int32_t f = current_->nodeFragment[node];
  const double magnitude = normal_force.norm();
  if (f < 0 || !(magnitude > 0)) return;
  Load& load = loads_[f];
  load.force += normal_force;
  load.moment += magnitude * point;
  load.magnitude += magnitude;
  load.section += section;
  load.surface += magnitude * surface_velocity;
}

int Restitution::apply(const sim::Body& body, double stiffness, double step, std::vector<Vec3>& force,
                       const RigidCounterpart* other, std::vector<RestitutionLoad>* reactions) {
  if (!active() || !(step > 0) || current_ == nullptr) return 0;
  const sim::TetMesh& m = body.mesh;
  const std::vector<int32_t>& of = current_->nodeFragment;
  // The fragments in contact, and their rigid motion: centre and momentum first, then
  // inertia and angular momentum about the centre (two passes over the nodes).
  struct Rigid {
    double mass = 0;
    Vec3 centre = Vec3::Zero(), momentum = Vec3::Zero(), angular = Vec3::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    bool fixed = false;
  };
  std::vector<Rigid> rigid(loads_.size());
  bool any = false;
  for (const Load& l : loads_) any = any || l.magnitude > 0;
  if (!any) return 0;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const int32_t f = of[n];
    if (f < 0 || !(loads_[f].magnitude > 0)) continue;
    Rigid& r = rigid[f];
    r.fixed = r.fixed || m.fixed[n];
    r.mass += m.mass[n];
    r.centre += m.mass[n] * m.world[n];
    r.momentum += m.mass[n] * m.velocity[n];
  }
  for (Rigid& r : rigid)
    if (r.mass > 0) r.centre /= r.mass;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const int32_t f = of[n];
    if (f < 0 || !(loads_[f].magnitude > 0)) continue;
    Rigid& r = rigid[f];
    const Vec3 x = m.world[n] - r.centre;
    r.angular += m.mass[n] * x.cross(m.velocity[n]);
    r.inertia += m.mass[n] * (x.squaredNorm() * Eigen::Matrix3d::Identity() - x * x.transpose());
  }
  // The damper's load (J at p) per fragment, as the rigid acceleration it gives.
  struct Kick {
    Vec3 linear = Vec3::Zero();   // J / M, m/s^2
    Vec3 angular = Vec3::Zero();  // alpha, 1/s^2
    bool on = false;
  };
  std::vector<Kick> kick(loads_.size());
  int count = 0;
  for (std::size_t f = 0; f < loads_.size(); ++f) {
    const Load& l = loads_[f];
    const Rigid& r = rigid[f];
    if (!(l.magnitude > 0) || r.fixed || !(r.mass > 0)) continue;
    const double resultant = l.force.norm();
    if (!(resultant > 0)) continue;
    const Eigen::LDLT<Eigen::Matrix3d> inertia(r.inertia);
    if (inertia.info() != Eigen::Success || !(inertia.vectorD().minCoeff() > 0)) continue;
    const Vec3 n = l.force / resultant;
    const Vec3 p = l.moment / l.magnitude;
    const Vec3 arm = p - r.centre;
    const Vec3 omega = inertia.solve(r.angular);
    // Relative to the surface (u = 0 for the ground: the same bits as without it).
    const Vec3 surface = l.surface / l.magnitude;
    const double vn = (r.momentum / r.mass + omega.cross(arm) - surface).dot(n);
    if (!(vn > 0)) continue;  // approaching or resting: the penalty's own damper acts
    const Vec3 rn = arm.cross(n);
    double wn = 1 / r.mass + rn.dot(inertia.solve(rn));
    if (other != nullptr) {  // the obstacle's mass is the pair's too
      const Vec3 ro = (p - other->centre).cross(n);
      wn += other->inverseMass + ro.dot(other->inverseInertia * ro);
    }
    const double spring = stiffness * l.section;  // K, N/m
    if (!(spring > 0)) continue;
    const double cap = 0.5 / (step * wn);
    const double c = std::isinf(zeta_) ? cap : std::min(2 * zeta_ * std::sqrt(spring / wn), cap);
    const double q = std::min(c * vn, resultant);
    if (!(q > 0)) continue;
    const Vec3 j = -q * n;
    kick[f].linear = j / r.mass;
    kick[f].angular = inertia.solve(arm.cross(j));
    kick[f].on = true;
    if (reactions != nullptr) reactions->push_back({j, p});
    ++count;
  }
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const int32_t f = of[n];
    if (f < 0 || !kick[f].on) continue;
    force[n] += m.mass[n] * (kick[f].linear + kick[f].angular.cross(m.world[n] - rigid[f].centre));
  }
  return count;
}

}  // namespace fracture::collide
