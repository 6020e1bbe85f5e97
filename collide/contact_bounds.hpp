#pragma once
// Mesh quantities the penalty contacts need for the automatic step and the automatic
// stiffness (shared by ground, tet-tet and rigid-obstacle contact).
#include <vector>

#include "sim/body.hpp"

namespace fracture::collide {

/// Largest (1.5 x largest face area) / (volume / 4) over the elements, 1/m: bounds the
/// contact section area per nodal volume. 1.5 x the largest face is a margin over any
/// planar section of a tetrahedron (the largest is below the largest face times 1.5).
double maxSectionPerNodeVolume(const sim::TetMesh& mesh);

/// At every free node i, m^2/kg (0 at fixed and massless nodes):
///   S_i = sum over the elements e around i of (1.5 x e's largest face area) / m_i,
/// m_i the lumped mass. A penalty k V (or damper z A v) in element e adds k A_e w w^T to
/// the stiffness (w the barycentric weights, in [0, 1], summing to one), so row i of
/// M^-1 K_contact sums to at most k S_i (Gershgorin; twice that when the other side
/// moves too): the row the automatic step adds to the elements' bound at node i
/// (sim/world.hpp). Never above the per-element maxSectionPerNodeVolume / rho (a mediant
/// of its ratios), and far below it for a sliver: its big faces share nodes with fat
/// elements whose mass the node carries.
std::vector<double> sectionPerNodeMass(const sim::TetMesh& mesh);
/// The largest S_i (the dampers' rate bound uses it).
double maxSectionPerNodeMass(const sim::TetMesh& mesh);

/// The automatic penalty stiffness of a body, N/m^3: (lambda + 2 mu) / h with h its mean
/// smallest element altitude, so a penetration of one element height costs a
/// strain-of-one pressure.
double automaticStiffness(const sim::Body& body);

/// Mean face area of the body's elements, material frame, m^2.
double meanFaceArea(const sim::TetMesh& mesh);

/// The automatic stiffness of the potential law E = k V^2 / 2 (contact_law.hpp), N/m^5:
/// automaticStiffness / meanFaceArea. Two flat faces pressed d together over a pair's
/// patch of area a store k (a d)^2 / 2 and push with k a^2 d, where the paper's law pushes
/// with k_paper a d; dividing by a typical face area keeps the force per penetration, and
/// so the bodies' typical penetration, about the paper law's.
double automaticPotentialStiffness(const sim::Body& body);

/// The potential law's Hessian row bound at every free node i, m^4/kg (0 at fixed and
/// massless nodes):
///   sum over the elements e around i of F_e S_e / m_i,
/// F_e the largest face area and S_e the surface area of e. The Hessian of k V^2 / 2 is
/// k (dV dV^T + V d2V). Row i of M^-1 k dV dV^T sums to k |dV/dx_i| sum_j |dV/dx_j| / m_i
/// (Gershgorin); |dV/dx_i| <= sum over e's faces f through i of int_f lambda_i = F_f / 3,
/// at most F_e, summed over the pairs of e (their polygons on e's faces do not overlap),
/// and sum_j |dV/dx_j| <= the surface of the intersection <= S_e (a convex subset of e).
/// V d2V is smaller by about the penetration over the element size; the callers allow
/// kPotentialHessianMargin for it.
std::vector<double> potentialRowPerNodeMass(const sim::TetMesh& mesh);
inline constexpr double kPotentialHessianMargin = 1.25;

/// Largest element surface area (sum of its four faces), material frame, m^2.
double maxElementSurface(const sim::TetMesh& mesh);

/// Acoustic impedance rho c of the body's material, kg/(m^2 s).
double impedance(const sim::Body& body);

/// World corners of element e.
std::array<sim::Vec3, 4> worldCorners(const sim::TetMesh& mesh, std::size_t e);

}  // namespace fracture::collide
