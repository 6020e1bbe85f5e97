#pragma once
// Tetrahedral meshes made elsewhere: gmsh .msh (format 4, ASCII) and TetGen .node/.ele.
// Read by hand rather than through gmsh::open so that every error names the file and
// line, and so that hostile headers (huge counts) cannot make us allocate unboundedly.
#include <string>

#include "app/meshing.hpp"

namespace fracture::app {

// Nodes and tetrahedra scaled by `scale`; not yet validated (see validateTetMesh).
RawTetMesh readTetFile(const std::string& path, double scale);
RawTetMesh readGmshMsh4(const std::string& path, double scale);
// `path` may name the .node or the .ele file; the other is found beside it.
RawTetMesh readTetGen(const std::string& path, double scale);

}  // namespace fracture::app
