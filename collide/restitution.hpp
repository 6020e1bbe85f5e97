#pragma once
// Restitution: how much of its normal speed a piece keeps when it bounces off a rigid
// surface (the ground, a box, sphere or mesh obstacle). docs/contact.md, "Restitution".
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
#include <vector>

#include "sim/body.hpp"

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

/// One pass's contacts of one body, gathered patch by patch (in a fixed order: the sums,
/// and so the bits, do not depend on threads), then turned into node forces.
class Restitution {
public:
  /// `restitution` in [0, 1]; 1 switches the damper off.
  explicit Restitution(double restitution = 1);
  bool active() const { return zeta_ > 0; }
  double dampingRatio() const { return zeta_; }

  /// Starts gathering for `body` (node fragments cached by mesh version).
  void begin(const sim::Body& body);
  /// A patch of the body: one of its nodes (names the fragment), the elastic normal force
  /// it gets from the surface (N, a vector), where that force acts, the patch's spring per
  /// unit k, dF/d(depth) / k (its section by the surface, m^2, for a force k V or k d A;
  /// the section squared, m^4, for the potential law's k V dV/dx), and the surface's
  /// velocity at `point` (m/s; zero for the ground).
  void add(int32_t node, const sim::Vec3& normal_force, const sim::Vec3& point, double section,
           const sim::Vec3& surface_velocity = sim::Vec3::Zero());
  /// Adds the damper's node forces for every fragment gathered since begin(). `stiffness`
  /// k (N/m^3, or N/m^5 with sections squared), `step` the largest step so far (0: off),
  /// `other` the dynamic obstacle pressed on (null: a surface of fixed path). Each load J
  /// given is appended to `reactions` if not null. Returns the number of fragments that
  /// got a force (for tests).
  int apply(const sim::Body& body, double stiffness, double step, std::vector<sim::Vec3>& force,
            const RigidCounterpart* other = nullptr, std::vector<RestitutionLoad>* reactions = nullptr);

private:
  struct Load {
    sim::Vec3 force = sim::Vec3::Zero();      // resultant normal force, N
    sim::Vec3 moment = sim::Vec3::Zero();     // sum |f| p, N m
    double magnitude = 0;                     // sum |f|, N
    double section = 0;                       // m^2 (or m^4)
    sim::Vec3 surface = sim::Vec3::Zero();    // sum |f| u, N m/s
  };
  struct Labels {
    std::uint64_t version = ~std::uint64_t(0);
    std::size_t nodes = 0, elements = 0;
    std::vector<int32_t> nodeFragment;  // -1: a node no element uses
    int32_t count = 0;
  };
  const Labels& labelsFor(const sim::Body& body);

  double zeta_ = 0;
  std::map<const sim::Body*, Labels> labels_;
  const Labels* current_ = nullptr;
  std::vector<Load> loads_;  // per fragment of the current body
};

}  // namespace fracture::collide
