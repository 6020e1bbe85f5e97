#include "app/mesh_io/gmsh_msh_file.hpp"

#include <gmsh.h>

#include <cmath>
#include <mutex>
#include <unordered_map>

#include "sim/error.hpp"

namespace fracture::app {

namespace {

constexpr int kLinearTetrahedron = 4;  // gmsh element type

std::string lastGmshError() {
  std::string err;
  gmsh::logger::getLastError(err);
  return err.empty() ? std::string() : ": " + err;
}

}  // namespace

RawTetMesh readMshThroughGmsh(const std::string& path, double scale) {
  // gmsh is one process-wide model: one reader at a time. Initializing again after
  // app/mesh_io/meshing.cpp did is harmless (gmsh keeps its state and says so, silently).
  static std::mutex gmshMutex;
  std::lock_guard<std::mutex> lock(gmshMutex);
  static std::once_flag once;
  std::call_once(once, [] {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
  });
  gmsh::clear();
  try {
    gmsh::open(path);
  } catch (...) {
    gmsh::clear();
    throw inputError(path + ": gmsh cannot read it" + lastGmshError());
  }
  RawTetMesh m;
  try {
    std::vector<int> types;
    gmsh::model::mesh::getElementTypes(types, 3);
    for (int type : types) {
      if (type == kLinearTetrahedron) continue;
      std::string name;
      int dim = 0, order = 0, nodes = 0, primary = 0;
      std::vector<double> local;
      gmsh::model::mesh::getElementProperties(type, name, dim, order, nodes, local, primary);
      throw inputError(path + ": holds volume elements of type '" + name +
                       "'; only linear tetrahedra (4 nodes) are read");
    }
    std::vector<std::size_t> nodeTags, tetTags, tetNodes;
    std::vector<double> coords, params;
    gmsh::model::mesh::getNodes(nodeTags, coords, params, -1, -1, false, false);
    gmsh::model::mesh::getElementsByType(kLinearTetrahedron, tetTags, tetNodes);
    if (nodeTags.empty() || tetTags.empty())
      throw inputError(path + ": gmsh read no tetrahedra from it" + lastGmshError());
    std::unordered_map<std::size_t, int32_t> index;
    index.reserve(nodeTags.size());
    for (std::size_t i = 0; i < nodeTags.size(); ++i) {
      const Vec3 x = scale * Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
      if (!x.allFinite())
        throw inputError(path + ": node " + std::to_string(nodeTags[i]) + " is not finite after scaling by " +
                         std::to_string(scale));
      index.emplace(nodeTags[i], int32_t(i));
      m.nodes.push_back(x);
    }
    for (std::size_t e = 0; e < tetTags.size(); ++e) {
      sim::Tet t;
      for (int k = 0; k < 4; ++k) {
        const auto it = index.find(tetNodes[4 * e + k]);
        if (it == index.end())
          throw inputError(path + ": tetrahedron " + std::to_string(tetTags[e]) + " refers to node " +
                           std::to_string(tetNodes[4 * e + k]) + ", which the file does not define");
        t[k] = it->second;
      }
      m.elements.push_back(t);
    }
  } catch (const Error&) {
    gmsh::clear();
    throw;
  } catch (...) {
    gmsh::clear();
    throw inputError(path + ": gmsh cannot read it" + lastGmshError());
  }
  gmsh::clear();
  return m;
}

}  // namespace fracture::app
