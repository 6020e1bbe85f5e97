#include "collide/restitution.hpp"

#include <Eigen/Dense>
#include <algorithm>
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

FragmentLabels::Entry& FragmentLabels::entry(const sim::Body& body) {
  const sim::TetMesh& m = body.mesh;
  Entry& l = entries_[&body];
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

const std::vector<int32_t>& FragmentLabels::of(const sim::Body& body) { return entry(body).nodeFragment; }

double FragmentMotion::inverseMassAlong(const Vec3& p, const Vec3& n) const {
  const Vec3 rn = (p - centre).cross(n);
  return 1 / mass + rn.dot(inverseInertia * rn);
}

std::vector<FragmentMotion> fragmentMotions(const sim::TetMesh& m, const std::vector<int32_t>& of,
                                            const std::vector<uint8_t>& wanted) {
  // Centre and momentum first, then inertia and angular momentum about the centre.
  struct Sums {
    double mass = 0;
    Vec3 first = Vec3::Zero(), momentum = Vec3::Zero(), angular = Vec3::Zero();
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    bool fixed = false;
  };
  std::vector<Sums> sums(wanted.size());
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const int32_t f = of[n];
    if (f < 0 || !wanted[f]) continue;
    Sums& r = sums[f];
    r.fixed = r.fixed || m.fixed[n];
    r.mass += m.mass[n];
    r.first += m.mass[n] * m.world[n];
    r.momentum += m.mass[n] * m.velocity[n];
  }
  std::vector<FragmentMotion> out(wanted.size());
  for (std::size_t f = 0; f < out.size(); ++f)
    if (sums[f].mass > 0) out[f].centre = sums[f].first / sums[f].mass;
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const int32_t f = of[n];
    if (f < 0 || !wanted[f]) continue;
    Sums& r = sums[f];
    const Vec3 x = m.world[n] - out[f].centre;
    r.angular += m.mass[n] * x.cross(m.velocity[n]);
    r.inertia += m.mass[n] * (x.squaredNorm() * Eigen::Matrix3d::Identity() - x * x.transpose());
  }
  for (std::size_t f = 0; f < out.size(); ++f) {
    const Sums& r = sums[f];
    if (!wanted[f] || r.fixed || !(r.mass > 0)) continue;
    const Eigen::LDLT<Eigen::Matrix3d> inertia(r.inertia);
    if (inertia.info() != Eigen::Success || !(inertia.vectorD().minCoeff() > 0)) continue;
    FragmentMotion& o = out[f];
    o.valid = true;
    o.mass = r.mass;
    o.velocity = r.momentum / r.mass;
    o.inverseInertia = inertia.solve(Eigen::Matrix3d::Identity());
    o.angularVelocity = o.inverseInertia * r.angular;
  }
  return out;
}

double reboundForce(double zeta, double speed, double inverse_mass, double spring, double push, double step,
                    int sharing) {
  if (!(speed > 0) || !(spring > 0) || !(push > 0) || !(step > 0) || !(inverse_mass > 0)) return 0;
  const double cap = 0.5 / (step * inverse_mass * std::max(1, sharing));
  const double c = std::isinf(zeta) ? cap : std::min(2 * zeta * std::sqrt(spring / inverse_mass), cap);
  return std::min(c * speed, push);
}

PatchSpring patchSpring(const ContactPatch& patch, ContactLaw law) {
  if (law != ContactLaw::Potential) return {patch.normal, patch.area};
  Vec3 ga = Vec3::Zero();
  for (int j = 0; j < 4; ++j) ga += patch.dV.gradient[j];
  const double a = ga.norm();
  return {a > 0 ? Vec3(-ga / a) : Vec3::Zero(), a * a};
}

namespace {

// A rigid load J at p on a fragment, as the acceleration field it gives.
struct Kick {
  Vec3 linear = Vec3::Zero();   // J / M, m/s^2
  Vec3 angular = Vec3::Zero();  // alpha, 1/s^2
  bool on = false;
};

void addKick(Kick& k, const FragmentMotion& f, const Vec3& j, const Vec3& p) {
  k.linear += j / f.mass;
  k.angular += f.inverseInertia * (p - f.centre).cross(j);
  k.on = true;
}

// Node i of a kicked fragment gets m_i (J / M + alpha x (x_i - c)).
void addKicks(const sim::TetMesh& m, const std::vector<int32_t>& of, const std::vector<Kick>& kick,
              const std::vector<FragmentMotion>& motion, std::vector<Vec3>& force) {
  for (std::size_t n = 0; n < m.nodeCount(); ++n) {
    const int32_t f = of[n];
    if (f < 0 || !kick[f].on) continue;
    force[n] += m.mass[n] * (kick[f].linear + kick[f].angular.cross(m.world[n] - motion[f].centre));
  }
}

}  // namespace

Restitution::Restitution(double restitution) : zeta_(dampingRatioForRestitution(restitution)) {}

void FragmentContacts::begin(const sim::Body& body) {
  body_ = &body;
  current_ = nullptr;  // labelled at the first patch: a body touching nothing costs nothing
  loads_.clear();
}

void FragmentContacts::add(int32_t node, const Vec3& normal_force, const Vec3& point, double section,
                           const Vec3& surface_velocity) {
  if (current_ == nullptr) {
    current_ = &labels_.of(*body_);
    loads_.assign(labels_.count(*body_), Load{});
  }
  const int32_t f = (*current_)[node];
  const double magnitude = normal_force.norm();
  if (f < 0 || !(magnitude > 0)) return;
  Load& load = loads_[f];
  load.force += normal_force;
  load.moment += magnitude * point;
  load.magnitude += magnitude;
  load.section += section;
  load.surface += magnitude * surface_velocity;
}

std::vector<FragmentMotion> FragmentContacts::motions(const sim::TetMesh& mesh) const {
  if (current_ == nullptr) return {};
  std::vector<uint8_t> wanted(loads_.size(), 0);
  bool any = false;
  for (std::size_t f = 0; f < loads_.size(); ++f) any = (wanted[f] = loads_[f].magnitude > 0) || any;
  if (!any) return {};
  return fragmentMotions(mesh, *current_, wanted);
}

int Restitution::apply(const sim::Body& body, double stiffness, double step, std::vector<Vec3>& force,
                       const RigidCounterpart* other, std::vector<RestitutionLoad>* reactions) {
  if (!active() || !(step > 0)) return 0;
  const std::vector<FragmentMotion> motion = contacts_.motions(body.mesh);
  if (motion.empty()) return 0;
  return apply(body, contacts_, motion, stiffness, step, force, other, reactions);
}

int Restitution::apply(const sim::Body& body, const FragmentContacts& contacts,
                       const std::vector<FragmentMotion>& motion, double stiffness, double step,
                       std::vector<Vec3>& force, const RigidCounterpart* other,
                       std::vector<RestitutionLoad>* reactions) const {
  if (!active() || !(step > 0) || motion.empty()) return 0;
  const std::vector<FragmentContacts::Load>& loads = contacts.loads();
  std::vector<Kick> kick(loads.size());
  int count = 0;
  for (std::size_t f = 0; f < loads.size(); ++f) {
    const FragmentContacts::Load& l = loads[f];
    const FragmentMotion& r = motion[f];
    const double resultant = l.force.norm();
    if (!r.valid || !(resultant > 0)) continue;
    const Vec3 n = l.force / resultant;
    const Vec3 p = l.moment / l.magnitude;
    double wn = r.inverseMassAlong(p, n);
    if (other != nullptr) {  // the obstacle's mass is the pair's too
      const Vec3 ro = (p - other->centre).cross(n);
      wn += other->inverseMass + ro.dot(other->inverseInertia * ro);
    }
    // Relative to the surface (u = 0 for the ground).
    const Vec3 surface = l.surface / l.magnitude;
    const double q = reboundForce(zeta_, (r.velocityAt(p) - surface).dot(n), wn, stiffness * l.section, resultant,
                                  step, 1);
    if (!(q > 0)) continue;  // approaching or resting: the penalty's own damper acts
    addKick(kick[f], r, -q * n, p);
    if (reactions != nullptr) reactions->push_back({-q * n, p});
    ++count;
  }
  if (count > 0) addKicks(body.mesh, contacts.nodeFragment(), kick, motion, force);
  return count;
}

PairRestitution::PairRestitution(double restitution) : zeta_(dampingRatioForRestitution(restitution)) {}

void PairRestitution::begin(std::span<const sim::Body> bodies) {
  bodies_ = bodies;
  of_.assign(bodies.size(), nullptr);  // labelled at a body's first patch
  loads_.clear();
}

const std::vector<int32_t>& PairRestitution::labelsOf(std::size_t body) {
  if (of_[body] == nullptr) of_[body] = &labels_.of(bodies_[body]);
  return *of_[body];
}

void PairRestitution::add(std::size_t body_a, int32_t node_a, std::size_t body_b, int32_t node_b,
                          const Vec3& normal_force_on_a, const Vec3& point, double spring) {
  const Side a{body_a, labelsOf(body_a)[node_a]}, b{body_b, labelsOf(body_b)[node_b]};
  const double magnitude = normal_force_on_a.norm();
  if (a.second < 0 || b.second < 0 || a == b || !(magnitude > 0)) return;
  // One entry per unordered pair: the smaller side first, the force as on it.
  const bool swap = b < a;
  Load& load = loads_[swap ? std::make_pair(b, a) : std::make_pair(a, b)];
  load.force += swap ? Vec3(-normal_force_on_a) : normal_force_on_a;
  load.moment += magnitude * point;
  load.magnitude += magnitude;
  load.spring += spring;
}

int PairRestitution::apply(std::span<const sim::Body> bodies, double step, sim::NodeForces& force) {
  if (!active() || !(step > 0) || loads_.empty()) return 0;
  std::vector<std::vector<uint8_t>> wanted(bodies.size());
  std::vector<std::vector<int>> sharing(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (of_[b] == nullptr) continue;  // no patch: no fragment of it is wanted
    const std::size_t count = labels_.count(bodies[b]);
    wanted[b].assign(count, 0);
    sharing[b].assign(count, 0);
  }
  for (const auto& [key, load] : loads_)
    for (const Side& s : {key.first, key.second}) {
      wanted[s.first][s.second] = 1;
      ++sharing[s.first][s.second];
    }
  std::vector<std::vector<FragmentMotion>> motion(bodies.size());
  std::vector<std::vector<Kick>> kick(bodies.size());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (std::find(wanted[b].begin(), wanted[b].end(), 1) == wanted[b].end()) continue;
    motion[b] = fragmentMotions(bodies[b].mesh, *of_[b], wanted[b]);
    kick[b].assign(wanted[b].size(), Kick{});
  }
  int count = 0;
  for (const auto& [key, l] : loads_) {
    const auto& [a, b] = key;
    const FragmentMotion& ma = motion[a.first][a.second];
    const FragmentMotion& mb = motion[b.first][b.second];
    const double resultant = l.force.norm();
    // A pinned piece on one side: the other side's own inverse mass alone.
    if ((!ma.valid && !mb.valid) || !(resultant > 0)) continue;
    const Vec3 n = l.force / resultant;  // pushes a out of b
    const Vec3 p = l.moment / l.magnitude;
    const Vec3 va = ma.valid ? ma.velocityAt(p) : Vec3::Zero(), vb = mb.valid ? mb.velocityAt(p) : Vec3::Zero();
    const double wn = (ma.valid ? ma.inverseMassAlong(p, n) : 0.0) + (mb.valid ? mb.inverseMassAlong(p, n) : 0.0);
    const int share = std::max(sharing[a.first][a.second], sharing[b.first][b.second]);
    const double q = reboundForce(zeta_, (va - vb).dot(n), wn, l.spring, resultant, step, share);
    if (!(q > 0)) continue;
    if (ma.valid) addKick(kick[a.first][a.second], ma, -q * n, p);
    if (mb.valid) addKick(kick[b.first][b.second], mb, q * n, p);
    ++count;
  }
  if (count > 0)
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (!kick[b].empty()) addKicks(bodies[b].mesh, *of_[b], kick[b], motion[b], force[b]);
  return count;
}

}  // namespace fracture::collide
