#pragma once
// The part of a tetrahedron inside the half-space {x : n.x < d}: its volume and
// centroid in closed form (1, 2 or 3 vertices inside), used for ground contact.
#include <array>

#include "sim/tet_mesh.hpp"

namespace fracture::collide {

using sim::Vec3;

struct HalfSpaceOverlap {
  double volume = 0;              // m^3
  Vec3 centroid = Vec3::Zero();   // world, m
  double crossSection = 0;        // area of the tet's section by the plane, m^2 (dV/d depth)
};

// n: unit normal pointing out of the half-space; d: offset (the plane is n.x = d).
HalfSpaceOverlap clipBelowPlane(const std::array<Vec3, 4>& x, const Vec3& n, double d);

// Barycentric coordinates of p in the tetrahedron x (sum to one).
std::array<double, 4> barycentric(const std::array<Vec3, 4>& x, const Vec3& p);

}  // namespace fracture::collide
