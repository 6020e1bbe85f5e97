#pragma once
// One deformable body: its mesh, its material and the scratch its force pass reuses.
#include <string>

#include "sim/internal_force.hpp"
#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct Body {
  std::string name;
  Material material;
  TetMesh mesh;
  ForceScratch scratch;
};

}  // namespace fracture::sim
