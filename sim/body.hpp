#pragma once
// One deformable body: its mesh, its materials and the scratch its force pass reuses.
#include <string>
#include <vector>

#include "sim/internal_force.hpp"
#include "sim/material.hpp"
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct Body {
  std::string name;
  Material material;  // material index 0: every element outside the scene's regions
  // Material indices 1.. (the scene's regions and CSG operands name them); element e has
  // materials()[mesh.elementMaterial(e)]. Empty: one material, the paper's body.
  std::vector<Material> regionMaterials;
  TetMesh mesh;
  ForceScratch scratch;

  Materials materials() const { return Materials(material, regionMaterials); }
};

}  // namespace fracture::sim
