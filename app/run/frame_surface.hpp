#pragma once
// The boundary surface of every body at one instant as closed 2-manifolds (sim/surface.hpp:
// a node where separate fans of faces meet is one vertex per fan), compacted to the nodes it uses:
// what the PLY writer and the renderer take.
#include <array>
#include <vector>

#include "sim/world.hpp"

namespace fracture::app {

struct BodySurface {
  std::vector<Eigen::Vector3f> vertices;           // world, m
  std::vector<std::array<uint32_t, 3>> triangles;  // outward, counter-clockwise
  std::vector<uint8_t> fracture;                   // per triangle: 1 crack surface, 0 original
  // Per triangle: the material index of the element it bounds (sim::TetMesh::
  // elementMaterial, 0 for a body of one material); empty is all 0.
  std::vector<uint8_t> material;
};

std::vector<BodySurface> extractSurfaces(const sim::World& world);

}  // namespace fracture::app
