#pragma once
// Restitution: how much of its normal speed a piece keeps when it bounces off a rigid
// surface (the ground). docs/contact.md, "Restitution".
//
// Why a second damper. The overlap penalty's damper (contact_law.hpp) is a pressure on the
// elements in contact, capped so one step cannot reverse the contact nodes' approach; the
// cap, set by those few nodes' small masses, is what binds. A compact piece then bounces
// on its own elasticity whatever the damping: an adobe block dropped flat from 0.31 m
// rebounded to 0.10 m with `damping` 0.5, 2.7 and 10 alike, and a tumbling one landing
// at 6 m/s rose higher than it fell (README, "The paper's scenes"). Animations then never
// end. This damper acts on the piece's rigid motion instead, whose mass is the whole
// fragment's, so a ratio of critical is reachable within the stable step.
//
// The law, per fragment of a body and per surface it presses on, each step:
//  - the fragment's rigid motion: mass M, centre c, velocity v = P / M, angular velocity
//    w = I^-1 L (P, L its nodes' momentum and angular momentum about c, I its inertia);
//  - its contact: n along the resultant F of the elastic normal forces on it, p their
//    F-weighted centroid, K = k A the contact's spring (k the penalty, A the sum of the
//    overlaps' sections by the surface: dF/d(depth)), w_n = 1/M + (r x n).I^-1 (r x n) with
//    r = p - c, and the rigid normal speed v_n = (v + w x r).n;
//  - only while the point separates (v_n > 0): a force -q n at p, q = min(C v_n, |F|), with
//    C = min(2 zeta sqrt(K / w_n), 0.5 / (h w_n)). It opposes the rebound and never pulls the
//    piece onto the surface harder than the contact pushes it away. The approach is left
//    to the penalty and its damper, so the impact's stresses, which crack the piece, are
//    the paper's.
//  - the force acts on the rigid motion alone: node i gets m_i (J / M + alpha x (x_i - c)),
//    J = -q n, alpha = I^-1 (r x J). These sum to J with moment r x J about c, give every
//    node a rigid acceleration (no strain), and their power is J.(v + w x r) = -q v_n <= 0.
// Against a rigid obstacle (rigid_contact.cpp) the same law with two changes:
//  - v_n is relative to the surface: v_n = (v + w x r - u).n, u the obstacle's surface
//    velocity at the patches, F-weighted like p (a rigid field: u at p);
//  - a dynamic obstacle (RigidCounterpart) is the pair's other mass: w_n adds its
//    1/M_o + (r_o x n).I_o^-1 (r_o x n), r_o = p - c_o, and the caller puts the reaction
//    -J at p on it (apply's `reactions`), so the pair's momentum is conserved. A scripted
//    obstacle's path is fixed: its share of the damper's power, J.u, is work it injects.
// zeta follows from the restitution e the scene asks for (dampingRatioForRestitution):
// exact for a rigid body on a linear spring, approximate for an elastic piece (measured in
// tests/collide/restitution_test.cpp).
#include <Eigen/Dense>
#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "collide/contact_law.hpp"
#include "sim/body.hpp"
#include "sim/external_force.hpp"

namespace fracture::collide {

/// The restitution of a rigid body on a linear spring with a damper of ratio zeta (of
/// critical) acting only while it separates, clamped never to pull:
///   e = exp(-zeta arccos(zeta) / sqrt(1 - zeta^2))      for zeta < 1,
///   e = exp(-zeta arccosh(zeta) / sqrt(zeta^2 - 1))    for zeta > 1 (exp(-1) at 1).
/// From release at the deepest point, the damped motion y = e^(-zeta t)(cos w_d t +
/// zeta/w_d sin w_d t) meets the clamp (k y = c |y'|) at w_d t = arccos(zeta), where the
/// speed is e^(-zeta t); the piece then leaves at that speed.
double restitutionOfDampingRatio(double zeta);

/// The inverse: zeta for a restitution e in [0, 1]; 0 at e = 1 (no damper), infinite at
/// e = 0 (the damper then takes the step's cap).
double dampingRatioForRestitution(double restitution);

/// The other side of the contact when it is a rigid body the damper's reaction moves (a
/// dynamic obstacle): its centre, inverse mass and world inverse inertia about the centre.
struct RigidCounterpart {
  sim::Vec3 centre = sim::Vec3::Zero();
  double inverseMass = 0;                                    // 1/kg
  Eigen::Matrix3d inverseInertia = Eigen::Matrix3d::Zero();  // 1/(kg m^2), world
};

/// The damper's load on one fragment: J (N) at `point` (m). Its reaction -J at `point`
/// is the obstacle's.
struct RestitutionLoad {
  sim::Vec3 force = sim::Vec3::Zero();
  sim::Vec3 point = sim::Vec3::Zero();
};

/// Node -> fragment labels of bodies (connected pieces, sim/fragments.hpp), cached by
/// the mesh's version.
class FragmentLabels {
public:
  /// Per node, the fragment index (-1: a node no element uses).
  const std::vector<int32_t>& of(const sim::Body& body);
  int32_t count(const sim::Body& body) { return entry(body).count; }

private:
  struct Entry {
    std::uint64_t version = ~std::uint64_t(0);
    std::size_t nodes = 0, elements = 0;
    std::vector<int32_t> nodeFragment;
    int32_t count = 0;
  };
  Entry& entry(const sim::Body& body);
  std::map<const sim::Body*, Entry> entries_;
};

/// The rigid motion of one fragment, from its nodes (lumped masses).
struct FragmentMotion {
  bool valid = false;  ///< false: not computed, pinned (a fixed node) or degenerate
  double mass = 0;
  sim::Vec3 centre = sim::Vec3::Zero(), velocity = sim::Vec3::Zero(), angularVelocity = sim::Vec3::Zero();
  Eigen::Matrix3d inverseInertia = Eigen::Matrix3d::Zero();
  sim::Vec3 velocityAt(const sim::Vec3& p) const { return velocity + angularVelocity.cross(p - centre); }
  /// 1/M + (r x n).I^-1 (r x n), r = p - c: the inverse mass a load along n at p meets.
  double inverseMassAlong(const sim::Vec3& p, const sim::Vec3& n) const;
};

/// The motions of the fragments of `mesh` flagged in `wanted` (indexed by fragment).
std::vector<FragmentMotion> fragmentMotions(const sim::TetMesh& mesh, const std::vector<int32_t>& node_fragment,
                                            const std::vector<uint8_t>& wanted);

/// One pass's contacts of one body with one surface (the ground, an obstacle), summed per
/// fragment patch by patch in a fixed order (the sums, and so the bits, do not depend on
/// threads): the gather the restitution damper and the rolling resistance share.
class FragmentContacts {
public:
  struct Load {
    sim::Vec3 force = sim::Vec3::Zero();    // resultant normal force, N
    sim::Vec3 moment = sim::Vec3::Zero();   // sum |f| p, N m
    double magnitude = 0;                   // sum |f|, N
    double section = 0;                     // m^2 (or m^4)
    sim::Vec3 surface = sim::Vec3::Zero();  // sum |f| u, N m/s
  };
  /// Starts gathering for `body` (node fragments cached by mesh version).
  void begin(const sim::Body& body);
  /// A patch: one of the body's nodes (names the fragment), the elastic normal force it
  /// gets from the surface (N, a vector), where it acts, its spring per unit k (see
  /// Restitution::add) and the surface's velocity at `point`.
  void add(int32_t node, const sim::Vec3& normal_force, const sim::Vec3& point, double section = 0,
           const sim::Vec3& surface_velocity = sim::Vec3::Zero());
  /// Per fragment; empty until a patch came.
  const std::vector<Load>& loads() const { return loads_; }
  /// The body's node fragments (valid once a patch came).
  const std::vector<int32_t>& nodeFragment() const { return *current_; }
  /// The rigid motions of the fragments with a load; empty when none has one.
  std::vector<FragmentMotion> motions(const sim::TetMesh& mesh) const;

private:
  FragmentLabels labels_;
  const sim::Body* body_ = nullptr;
  const std::vector<int32_t>* current_ = nullptr;  // body_'s labels, once a patch came
  std::vector<Load> loads_;
};

/// The law: the damper's force q (N, >= 0) on a contact separating at `speed` (m/s, > 0),
/// meeting the inverse mass w_n, with spring K (N/m) and elastic push |F| (N), the cap
/// shared among `sharing` contacts of the same piece: min(min(2 zeta sqrt(K / w_n),
/// 0.5 / (h w_n sharing)) speed, |F|). 0 when not separating.
double reboundForce(double zeta, double speed, double inverse_mass, double spring, double push, double step,
                    int sharing);

/// Where an overlap patch pushes its first side and how stiffly, for the damper: the
/// potential law's force k V a along n = -sum_a dV/dx_i / a (a its norm) has the spring
/// dF/d(depth) = k a^2 (dV/dd = a); the paper law's k V along its normal, k a.
struct PatchSpring {
  sim::Vec3 normal = sim::Vec3::Zero();  ///< unit, pushes the first side out (zero if a = 0)
  double perStiffness = 0;               ///< spring / k: m^4 (potential) or m^2 (paper)
};
PatchSpring patchSpring(const ContactPatch& patch, ContactLaw law);

/// One pass's contacts of one body with a surface (the ground, an obstacle), gathered patch by
/// patch (in a fixed order: the sums, and so the bits, do not depend on threads), then
/// turned into node forces.
class Restitution {
public:
  /// `restitution` in [0, 1]; 1 switches the damper off.
  explicit Restitution(double restitution = 1);
  bool active() const { return zeta_ > 0; }
  double dampingRatio() const { return zeta_; }

  /// Starts gathering for `body` (node fragments cached by mesh version).
  void begin(const sim::Body& body) { contacts_.begin(body); }
  /// A patch of the body: one of its nodes (names the fragment), the elastic normal force
  /// it gets from the surface (N, a vector), where that force acts, the patch's spring per
  /// unit k, dF/d(depth) / k (its section by the surface, m^2, for a force k V or k d A;
  /// the section squared, m^4, for the potential law's k V dV/dx), and the surface's
  /// velocity at `point` (m/s; zero for the ground).
  void add(int32_t node, const sim::Vec3& normal_force, const sim::Vec3& point, double section,
           const sim::Vec3& surface_velocity = sim::Vec3::Zero()) {
    contacts_.add(node, normal_force, point, section, surface_velocity);
  }
  /// Adds the damper's node forces for every fragment gathered since begin(). `stiffness`
  /// k (N/m^3, or N/m^5 with sections squared), `step` the step being taken (0: off),
  /// `other` the dynamic obstacle pressed on (null: a surface of fixed path). Each load J
  /// given is appended to `reactions` if not null. Returns the number of fragments that
  /// got a force (for tests).
  int apply(const sim::Body& body, double stiffness, double step, std::vector<sim::Vec3>& force,
            const RigidCounterpart* other = nullptr, std::vector<RestitutionLoad>* reactions = nullptr);
  /// The same from a gather the caller made and shares (GroundContact: one gather and one
  /// motions pass per step for this damper and the rolling resistance): `contacts` gathered
  /// for `body`, `motion` = contacts.motions(body.mesh), not empty.
  int apply(const sim::Body& body, const FragmentContacts& contacts, const std::vector<FragmentMotion>& motion,
            double stiffness, double step, std::vector<sim::Vec3>& force, const RigidCounterpart* other = nullptr,
            std::vector<RestitutionLoad>* reactions = nullptr) const;

private:
  double zeta_ = 0;
  FragmentContacts contacts_;
};

/// The same damper between two fragments (of one body or of two) pressed together:
/// n along the resultant normal force on the first, p the force-weighted centroid, K the
/// sum of the patches' springs, the separation speed (v_a(p) - v_b(p)).n of their rigid
/// motions, w_n the sum of both sides' inverse masses along n at p; the first gets -q n
/// at p and the second +q n (momentum and angular momentum kept to rounding).
class PairRestitution {
public:
  explicit PairRestitution(double restitution = 1);
  bool active() const { return zeta_ > 0; }
  void begin(std::span<const sim::Body> bodies);
  /// A patch between body_a's element holding node_a and body_b's holding node_b: the
  /// elastic normal force on side a (N), its point, and the patch's spring dF/d(depth) (N/m).
  void add(std::size_t body_a, int32_t node_a, std::size_t body_b, int32_t node_b, const sim::Vec3& normal_force_on_a,
           const sim::Vec3& point, double spring);
  /// Adds the node forces; returns the number of fragment pairs damped.
  int apply(std::span<const sim::Body> bodies, double step, sim::NodeForces& force);

private:
  using Side = std::pair<std::size_t, int32_t>;  // body, fragment
  struct Load {
    sim::Vec3 force = sim::Vec3::Zero();
    sim::Vec3 moment = sim::Vec3::Zero();
    double magnitude = 0;
    double spring = 0;
  };
  const std::vector<int32_t>& labelsOf(std::size_t body);
  double zeta_ = 0;
  FragmentLabels labels_;
  std::span<const sim::Body> bodies_;
  std::vector<const std::vector<int32_t>*> of_;  // per body, once it has a patch
  std::map<std::pair<Side, Side>, Load> loads_;
};

}  // namespace fracture::collide
