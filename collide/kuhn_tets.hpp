#pragma once
// A box as tetrahedra: the six Kuhn tets of the cube, which the box obstacles intersect
// with the bodies' elements and with the ground (rigid_contact.cpp, obstacle_contact.cpp).
#include <array>

#include "collide/tet_geometry.hpp"

namespace fracture::collide {

// The cube [-1, 1]^3 as six tets around its 0-7 diagonal (corner c: bit 0 -> +x, bit 1
// -> +y, bit 2 -> +z), each with the mask of its faces on the cube's surface.
struct KuhnTets {
  std::array<std::array<Eigen::Vector3d, 4>, 6> corners;
  std::array<unsigned, 6> surfaceMask;
};

const KuhnTets& kuhnTets();

}  // namespace fracture::collide
