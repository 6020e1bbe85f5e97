#pragma once
// A sphere as tetrahedra, for the exact overlap volume of a sphere obstacle with the
// bodies' elements (rigid_contact.hpp, `method: overlap_volume`): an icosahedron
// subdivided twice (320 triangles, its vertices on the sphere) and fanned from the
// centre into 320 tets, scaled so that their union has the sphere's volume. Why a
// polytope: a tet's overlap with a ball has no closed form that the potential law's
// gradient could use, while the box's clipping machinery (intersectTets,
// overlapGradient) is exact for any convex polytope cut into tets. The scaled polytope's
// surface lies between 0.9936 r (the nearest face plane) and 1.0115 r (the vertices):
// within 3 mm of the walls' 0.25 m ball (tests/collide/sphere_tets_test.cpp).
#include <array>
#include <vector>

#include "collide/tet_geometry.hpp"

namespace fracture::collide {

struct SphereTets {
  // Unit sphere: corner 0 of every tet is the centre (0, 0, 0); face 0 (opposite it) is
  // the polytope's surface.
  std::vector<std::array<Eigen::Vector3d, 4>> corners;
  double scale = 1;  // the vertices' distance from the centre (equal volume), > 1
  // Each tet lies in the cone from the centre about `axis` (unit) of half-angle beta, the
  // smallest about its vertices' mean direction that holds its three outer vertices (a
  // spherical cap holds the spherical triangle its vertices span): cos and sin of beta.
  std::vector<Eigen::Vector3d> axis;
  std::vector<double> cosHalfAngle, sinHalfAngle;
};

const SphereTets& sphereTets();

}  // namespace fracture::collide
