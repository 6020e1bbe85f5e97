#pragma once
// Tetrahedral meshes made elsewhere: gmsh .msh and TetGen .node/.ele. ASCII .msh format 4
// and TetGen are read by hand so that every error names the file and line, and so that
// hostile headers (huge counts) cannot make us allocate unboundedly; .msh format 2 and
// binary files go through gmsh's own reader (app/mesh_io/gmsh_msh_file.hpp).
#include <string>
#include <string_view>

#include "app/mesh_io/meshing.hpp"

namespace fracture::app {

// Nodes and tetrahedra scaled by `scale`; not yet validated (see validateTetMesh).
RawTetMesh readTetFile(const std::string& path, double scale);
RawTetMesh readGmshMsh4(const std::string& path, double scale);
// `path` may name the .node or the .ele file; the other is found beside it.
RawTetMesh readTetGen(const std::string& path, double scale);
// The same from text in memory (the paths name it in messages): what the loaders
// above call after reading the files, and what tests/fuzz drives directly.
RawTetMesh parseGmshMsh4(std::string_view text, const std::string& path, double scale);
RawTetMesh parseTetGen(std::string_view nodeText, const std::string& nodePath, std::string_view eleText,
                       const std::string& elePath, double scale);

}  // namespace fracture::app
