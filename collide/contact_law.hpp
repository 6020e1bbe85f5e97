#pragma once
// The contact law: one home for the penalty every contact in collide/ applies (tet-tet
// and node penetration in tet_contact.cpp / tet_node_contact.cpp, the ground in
// ground_contact.cpp, box, sphere and mesh obstacles in rigid_contact.cpp). docs/contact.md
// derives it; in short, for an overlap of volume V between a tet A and a tet B (or the
// ground, or a rigid obstacle):
//
//  - Potential (the default, `contact.law: potential`): the stored energy is
//      E = k V^2 / 2,   force on node i  f_i = -dE/dx_i = -k V dV/dx_i,
//    with dV/dx_i exact (overlapGradient / halfSpaceGradient). Elastic contact is then
//    conservative: a symplectic integrator keeps the total energy bounded. V is invariant
//    under a rigid motion of both sides together, so sum_i dV/dx_i = 0 and
//    sum_i x_i x dV/dx_i = 0: the pair's linear and angular momentum are conserved.
//    Damping acts along the same gradient: with Vdot = sum_i dV/dx_i . v_i,
//      f_i = -max(0, k V + c Vdot) dV/dx_i,   c = z / a,
//    a = |sum over A's nodes of dV/dx_i| (the patch area projected on the contact normal)
//    and z the damping impedance, so the damping pressure is z v_n as in the paper's law.
//    Its power, -(p - k V) Vdot with p - k V between -k V and c Vdot (the sign of Vdot), is never positive,
//    pair by pair. c is capped at 0.5 / (h sum_i |dV/dx_i|^2 / m_i): one step removes at
//    most half of Vdot and never reverses it, so the damping needs no room in the stable
//    step (dampingRateBound is 0 for this law).
//    Against a half-space (the ground) the potential law stores k psi, psi the integral of
//    the depth over the overlap (halfSpacePotential): the same force k V on a body as the
//    paper's, for any tessellation, and a fully submerged element is pushed up, not
//    crushed (-k V dV/dx_i would shrink it).
//  - Paper (`contact.law: paper`, O'Brien & Hodgins 1999 sec. 3.3): force on A
//      f = max(0, k V - z a v_n) n
//    at the overlap centroid, n and a from the area-weighted normal of the surface
//    polygons. Not the gradient of an energy when the overlap changes shape; kept for
//    comparison. Energy reported as k V^2 / (2 a) (exact for flat faces).
//  - Friction (both laws, collide/friction.hpp): Coulomb with a regularised stick, a
//    point force at the overlap centroid on A and its negation on B, split by barycentric
//    weights (net force and moment exact), |f_t| <= mu f_n with f_n the normal force.
//  - Rigid against rigid (a dynamic obstacle on the ground or on another obstacle,
//    obstacle_contact.hpp): the hydrostatic energy E = k psi of the overlap, k V along
//    the contact normal through the overlap's centre of buoyancy (rigidResponse), with a
//    damper of ratio zeta to critical and the same friction. Where two rigid shapes have
//    no contact plane (box against box) psi integrates one box's depth field over the exact
//    overlap, its gradient as force and moment (rigidFieldResponse).
//  - Node contacts (sphere and mesh obstacles, the node_penetration method) push a node
//    at depth d over its area A with the pressure k d - z v_n (nodePressure): not an
//    overlap, and not changed by `contact.law`, except that the potential law caps its
//    damping the same way.
#include <array>
#include <cstdint>

#include "collide/friction.hpp"
#include "collide/halfspace_overlap.hpp"
#include "collide/tet_intersection.hpp"

namespace fracture::collide {

enum class ContactLaw : std::uint8_t { Potential, Paper };

/// The gradient of an overlap volume with respect to the nodes of the two sides: nodes
/// 0..3 are the first tet's, 4..7 the second's (zero for the ground).
struct OverlapGradient {
  std::array<Eigen::Vector3d, 8> gradient;  ///< dV/dx_i, m^2
  OverlapGradient() { gradient.fill(Eigen::Vector3d::Zero()); }
};

/// dV/dx_i of V = |A n B| from the polygons of the intersection. Moving node i of A moves
/// the planes of A's faces through i, and the boundary of P = A n B with them; a point x
/// of face f moves with lambda_i(x) times node i's motion (lambda_i the linear hat of
/// node i on face f), so by the transport theorem
///   dV/dx_i = sum over the polygons P_f of P on A's faces f through i of
///             n_f int_{P_f} lambda_i dA = area_vector(P_f) lambda_i(centroid(P_f)),
/// lambda_i being linear. Likewise for B. Zero when the intersection has no volume (the
/// polygons' volume below kOverlapRelativeVolumeTolerance L^3, as overlapMoments).
/// Where two faces are exactly coplanar V is not differentiable; the clip keeps such a
/// polygon once, as A's (tet_intersection.hpp), which gives one of the one-sided
/// derivatives.
OverlapGradient overlapGradient(const TetIntersection& intersection, const Tet& a, const Tet& b);

/// overlapMoments's volume and centroid and, when that volume exceeds `gradientAbove`,
/// overlapGradient's dV/dx_i, from one walk over the polygons: each fan triangle's cross
/// products are formed once (overlapMoments and overlapGradient each formed them, and
/// each summed the volume). The same operations on the same numbers in the same order
/// as the two calls (the build contracts no multiply-add), so the same bits. The narrow
/// phase's potential law (tet_contact.cpp) needs no more: the area normals and surface
/// area of TetOverlap are left zero, and no gradient is formed for a pair whose overlap
/// stays within its allowance.
struct OverlapVolumeGradient {
  double volume = 0;                                   ///< as TetOverlap::volume, m^3
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< as TetOverlap::centroid, m
  OverlapGradient gradient;                            ///< zero unless volume > gradientAbove, m^2
};
OverlapVolumeGradient overlapVolumeGradient(const TetIntersection& intersection, const Tet& a, const Tet& b,
                                            double gradientAbove);

/// dV/dx_i (i = 0..3) of V = |T n H|, H = {x : normal.x < offset} a fixed half-space
/// (normal unit): the same sum over T's faces clipped to H; the cap on the plane does
/// not move.
OverlapGradient halfSpaceGradient(const Tet& tet, const Eigen::Vector3d& normal, double offset);

/// The hydrostatic potential of a tet in the half-space H (normal unit): psi =
/// integral over T n H of the depth d(x) = offset - normal.x, m^4 (= V d(centroid)), and
/// its gradient: moving a face moves the boundary of T n H where the integrand is d, so
///   dpsi/dx_i = sum over T's faces f through i of n_f integral_{P_f} d lambda_i dA
/// (the cap on the plane, where d = 0, adds nothing): the pressure k d on the submerged
/// faces, shared out by the hats. Summed over a body the faces between elements cancel
/// (the pressure is continuous), so the total force is k V n for any tessellation, the
/// paper's k V (Archimedes). Each fan triangle's integral of the quadratic d lambda_i is
/// exact by the edge-midpoint rule.
struct HalfSpacePotential {
  double psi = 0;  ///< m^4
  OverlapGradient gradient;  ///< dpsi/dx_i, m^3
};
HalfSpacePotential halfSpacePotential(const Tet& tet, const Eigen::Vector3d& normal, double offset);

/// All the ground contact needs of one tet (normal unit), from one clip of its faces:
/// halfSpaceOverlap's volume, centroid and section, halfSpaceGradient's dV/dx_i and
/// halfSpacePotential's psi and dpsi/dx_i. The two functions above are this one's parts
/// (each face clipped once, and the overlap taken once, where they each did both): the
/// same operations on the same numbers, so the same bits as before it.
struct HalfSpaceContact {
  TetHalfSpaceOverlap overlap;
  OverlapGradient volumeGradient;  ///< dV/dx_i, m^2
  HalfSpacePotential potential;
};
HalfSpaceContact halfSpaceContact(const Tet& tet, const Eigen::Vector3d& normal, double offset);

struct ContactLawSettings {
  ContactLaw law = ContactLaw::Potential;
  /// k: N/m^5 for the potential law (E = k V^2 / 2), N/m^3 for the paper's (f = k V).
  double stiffness = 0;
  /// z, kg/(m^2 s): the damping pressure per unit normal speed.
  double impedance = 0;
  FrictionSettings friction;
};

/// One overlap as the law sees it: up to eight nodes, the first side's (0..3) then the
/// second's (4..7; count 4 when the other side is the ground or a rigid obstacle, whose
/// motion the caller subtracts from the velocities).
struct ContactPatch {
  int count = 8;
  double volume = 0;  ///< penalised overlap, m^3
  OverlapGradient dV;  ///< potential law: dV/dx_i
  /// Potential law against a half-space: the elastic energy is k psi (halfSpacePotential,
  /// k in N/m^3) instead of k V^2 / 2; the damping still acts along dV.
  bool hydrostatic = false;
  HalfSpacePotential pressure;
  std::array<double, 8> weight{};          ///< barycentric weight of the centroid in the node's tet
  std::array<Eigen::Vector3d, 8> velocity;  ///< m/s, relative to a rigid other side
  std::array<double, 8> inverseMass{};      ///< 1/kg, 0 for a fixed node
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< paper law: unit, pushes the first side out
  double area = 0;  ///< paper law: the projected contact area a, m^2
  ContactPatch() { velocity.fill(Eigen::Vector3d::Zero()); }
};

struct ContactResponse {
  std::array<Eigen::Vector3d, 8> force;  ///< N on each node of the patch
  double energy = 0;                     ///< stored elastic energy, J
  double normalForce = 0;                ///< f_n, N (the friction's bound is mu f_n)
  /// The friction f_t = -gamma v_t at the patch's point, on the first side (in `force`
  /// as +w_i f_t on the first side's nodes, -w_i f_t on the second's), N, and its gamma,
  /// N s/m: what collide/shared_stick_cap.hpp scales where patches share a node. Set by
  /// contactResponse; nodePressure and rigidResponse leave them 0 (their friction is in
  /// `force`, one node or body per response, and no shared cap acts on it).
  Eigen::Vector3d friction = Eigen::Vector3d::Zero();
  double frictionGain = 0;
  ContactResponse() { force.fill(Eigen::Vector3d::Zero()); }
};

/// The law on one overlap. `step`: the step being taken (0 before the first:
/// the potential law's damping is then off, its cap needs the step), s.
ContactResponse contactResponse(const ContactLawSettings& settings, const ContactPatch& patch, double step);

/// A node pressed `depth` (m) through a surface of outward unit `normal` over `area`
/// (m^2): force on the node max(0, area (k d - z v_n)) normal plus friction, v_rel the
/// node's velocity relative to the surface point, m/s. k in N/m^3. Energy k d^2 area / 2.
/// Under the potential law z is capped at 0.5 / (h area inverse_mass).
ContactResponse nodePressure(const ContactLawSettings& settings, double depth, double area,
                             const Eigen::Vector3d& normal, const Eigen::Vector3d& relative_velocity,
                             double inverse_mass, double step);

/// Two rigid bodies (or a rigid body and the ground) overlapping: the geometry the law
/// needs, computed by collide/obstacle_contact.cpp for each pair of shapes.
struct RigidOverlap {
  double volume = 0;  ///< V, m^3
  double psi = 0;     ///< the hydrostatic potential per unit k, m^4: dpsi/d(depth) = V
  double area = 0;    ///< the overlap's section by the contact plane, m^2: dV/d(depth)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, pushes the first body out of the second
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< on the contact plane, on the line of the elastic force, m
};

struct RigidLawSettings {
  double stiffness = 0;     ///< k, N/m^3: the elastic force is k V
  double dampingRatio = 0;  ///< zeta, of the critical damping 2 sqrt(k area m)
  FrictionSettings friction;
};

/// The law between two rigid bodies: force on the first at `overlap.point`
///   f = max(0, k V - c v_n) n + friction,  c = min(2 zeta sqrt(k a / w_n), 0.5 / (h w_n)),
/// v_n = relative_velocity . n (first minus second, negative while approaching), w_n and
/// w_t the pair's inverse effective masses at the point along n and along the slip, 1/kg.
/// k V n at the centre of buoyancy is the resultant of the pressure k d on the overlap's
/// boundary, the gradient of E = k psi: elastic contact is conservative. The damping is
/// capped like the bodies' (one step removes at most half of v_n, never reverses it) and
/// never pulls. Energy k psi, J. `step`: the step being taken (0: no damping).
ContactResponse rigidResponse(const RigidLawSettings& settings, const RigidOverlap& overlap,
                              const Eigen::Vector3d& relative_velocity, double normal_inverse_mass,
                              double tangent_inverse_mass, double step);

/// Two rigid bodies whose overlap has no contact plane (a box against a box,
/// box_box_overlap.hpp): the hydrostatic potential psi = integral over the overlap of
/// one body's depth field phi (the distance to its surface), and its gradient with
/// respect to each side's rigid motion, translation and rotation about the side's
/// centre. Side 1's gradient is side 0's carried over by the invariance of psi under a
/// motion of both (d/dx_1 = -d/dx_0, d/dtheta_1 = -d/dtheta_0 - (c_0 - c_1) x d/dx_0),
/// so the two sides' loads balance, force and moment, to rounding.
struct RigidFieldOverlap {
  double volume = 0;  ///< V, m^3
  double psi = 0;     ///< m^4
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< of the overlap, m: where damping and friction act
  Eigen::Vector3d section = Eigen::Vector3d::Zero();   ///< dV/dx_0, m^2: -section / |section| pushes side 0 out
  std::array<Eigen::Vector3d, 2> centre{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< each side's, m
  std::array<Eigen::Vector3d, 2> dPsidx{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< m^3
  std::array<Eigen::Vector3d, 2> dPsidtheta{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< m^4, world axes
  /// The damper's shape: integral of g g^T dA over the surface the field pushes on (the
  /// moving side's inside the other), g = (N, (x - c_0) x N): a pressure z v_n there,
  /// v_n the relative normal speed, gives side 0 the wrench -z D u (u the relative
  /// twist about c_0).
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();
};

/// How one rigid side moves and responds (inverse mass and inertia 0: static or scripted).
struct RigidSide {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();         ///< of the centre, m/s
  Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();  ///< rad/s
  double inverseMass = 0;                                     ///< 1/kg
  Eigen::Matrix3d inverseInertia = Eigen::Matrix3d::Zero();   ///< world frame, 1/(kg m^2)
};

/// Loads on the two sides of a RigidFieldOverlap: force, and torque about each side's centre.
struct RigidWrench {
  std::array<Eigen::Vector3d, 2> force{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};   ///< N
  std::array<Eigen::Vector3d, 2> torque{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  ///< N m
  double energy = 0;       ///< J
  double normalForce = 0;  ///< along the normal, N: the friction's bound is mu times it
};

/// The hydrostatic rule where the contact plane is a depth field: E = k psi, the elastic
/// loads -k dpsi/d(x, theta), its exact gradient (conservative; the pressure k phi on
/// side 0's surface inside side 1, k V on a flat patch as rigidResponse). Damping as a
/// pressure z v_n on the same surface (overlap.damping), so it also damps rocking:
/// z = 2 zeta sqrt(k a / w_n) / a (a ratio zeta of critical for the normal motion,
/// a = |section|, w_n the pair's inverse mass along the normal at the centroid), capped
/// at 0.5 / (h trace(W D)) (W the pair's inverse mass for a wrench about c_0: one step
/// removes at most half of any motion), and scaled down where it would pull along the
/// normal n = -section / a; its power -z u^T D u is never positive. Friction at the
/// centroid, bounded by mu times the normal force. `step`: the step being taken.
RigidWrench rigidFieldResponse(const RigidLawSettings& settings, const RigidFieldOverlap& overlap,
                               const std::array<RigidSide, 2>& sides, double step);

}  // namespace fracture::collide
