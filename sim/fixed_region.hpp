#pragma once
// Regions that pin a body's nodes in place: a clamped bar, a wall attached to the ground.
#include <optional>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct FixedRegion {
  enum class Kind { Box, BelowPlane } kind = Kind::Box;
  Vec3 boxMin = Vec3::Zero(), boxMax = Vec3::Zero();  // world, m (Box)
  Vec3 planeNormal = Vec3::UnitZ();                   // unit (BelowPlane)
  double planeOffset = 0;                              // nodes with n.x <= offset are fixed, m
  bool contains(const Vec3& x) const;
};

// Pins every node whose world position lies in the region; returns how many it pinned.
std::size_t fixNodes(TetMesh& mesh, const FixedRegion& region);

}  // namespace fracture::sim
