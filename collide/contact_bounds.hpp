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

/// The bound the automatic step uses, m^2/kg: the largest over the free nodes i of
///   S_i = sum over the elements e around i of (1.5 x e's largest face area) / m_i,
/// m_i the lumped mass. A penalty k V (or damper z A v) in element e adds k A_e w w^T to
/// the stiffness (w the barycentric weights, in [0, 1], summing to one), so a row of
/// M^-1 K_contact sums to at most k S_i (Gershgorin; twice that when the other side
/// moves too). Never above the per-element maxSectionPerNodeVolume / rho (a mediant of
/// its ratios), and far below it for a sliver: its big faces share nodes with fat
/// elements whose mass the node carries.
double maxSectionPerNodeMass(const sim::TetMesh& mesh);

/// Mean over the elements of the smallest vertex-to-face altitude, material frame, m.
double meanMinimumAltitude(const sim::TetMesh& mesh);

/// The automatic penalty stiffness of a body, N/m^3: (lambda + 2 mu) / h with h its mean
/// smallest element altitude, so a penetration of one element height costs a
/// strain-of-one pressure.
double automaticStiffness(const sim::Body& body);

/// Acoustic impedance rho c of the body's material, kg/(m^2 s).
double impedance(const sim::Body& body);

/// World corners of element e.
std::array<sim::Vec3, 4> worldCorners(const sim::TetMesh& mesh, std::size_t e);

}  // namespace fracture::collide
