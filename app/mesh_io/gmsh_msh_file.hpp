#pragma once
// gmsh .msh files of any version gmsh reads (2.2 and 4.1, ASCII and binary) through
// gmsh's own reader: nodes and linear tetrahedra, scaled, not yet validated (the caller
// runs validateTetMesh, as for the other mesh files).
#include <string>

#include "app/mesh_io/meshing.hpp"

namespace fracture::app {

// Error(Input) naming the file when gmsh cannot read it, when it holds no tetrahedra, or
// when it holds other volume elements (quadratic tetrahedra, hexahedra, ...).
RawTetMesh readMshThroughGmsh(const std::string& path, double scale);

}  // namespace fracture::app
