#include "app/mesh_io/meshing.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <new>

#include "app/mesh_io/surface_file.hpp"
#include "app/mesh_io/tet_file.hpp"
#include "app/scene/scalar_number.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

using DimTags = std::vector<std::pair<int, int>>;

// gmsh is a process-wide singleton: initialize once, silence its terminal output.
void ensureGmsh() {
  static std::once_flag once;
  std::call_once(once, [] {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);  // deterministic meshes
  });
}

std::string gmshError(const std::string& what) {
  std::string err;
  gmsh::logger::getLastError(err);
  return what + (err.empty() ? std::string() : ": " + err);
}

void place(const DimTags& dt, const Placement& p) {
  const Eigen::AngleAxisd aa(p.orientation);
  if (aa.angle() != 0)
    gmsh::model::occ::rotate(dt, 0, 0, 0, aa.axis().x(), aa.axis().y(), aa.axis().z(), aa.angle());
  if (p.position.norm() != 0) gmsh::model::occ::translate(dt, p.position.x(), p.position.y(), p.position.z());
}

// Whether an operand below s (not s itself) names its own material.
bool namesAMaterial(const Shape& s) {
  for (const Shape& c : s.children)
    if (!c.material.empty() || namesAMaterial(c)) return true;
  return false;
}

DimTags buildOcc(const Shape& s) {
  namespace occ = gmsh::model::occ;
  DimTags out;
  switch (s.type) {
    case Shape::Type::Box:
      out = {{3, occ::addBox(-s.size.x() / 2, -s.size.y() / 2, -s.size.z() / 2, s.size.x(), s.size.y(), s.size.z())}};
      break;
    case Shape::Type::Sphere: out = {{3, occ::addSphere(0, 0, 0, s.radius)}}; break;
    case Shape::Type::Cylinder: out = {{3, occ::addCylinder(0, 0, -s.height / 2, 0, 0, s.height, s.radius)}}; break;
    case Shape::Type::Bowl: {
      // A hollow hemisphere opening upward: rim in the plane z = 0, bottom at z = -radius.
      const int outer = occ::addSphere(0, 0, 0, s.radius);
      const int inner = occ::addSphere(0, 0, 0, s.radius - s.thickness);
      const double r = 2 * s.radius;
      const int lid = occ::addBox(-r, -r, 0, 2 * r, 2 * r, r);
      std::vector<std::vector<std::pair<int, int>>> map;
      DimTags shell;
      occ::cut({{3, outer}}, {{3, inner}, {3, lid}}, shell, map);
      out = shell;
      break;
    }
    case Shape::Type::Union:
    case Shape::Type::Difference:
    case Shape::Type::Intersection: {
      DimTags base = buildOcc(s.children[0]), tools;
      for (std::size_t i = 1; i < s.children.size(); ++i) {
        const DimTags t = buildOcc(s.children[i]);
        tools.insert(tools.end(), t.begin(), t.end());
      }
      std::vector<DimTags> map;
      // A union whose operands name materials is cut into its pieces (gmsh's boolean
      // fragments: the overlaps become volumes of their own) and not fused, so the faces
      // between operands stay in the model and the mesh conforms to them: no element
      // straddles two operands' materials. A union of one material is fused as before.
      if (s.type == Shape::Type::Union && namesAMaterial(s)) occ::fragment(base, tools, out, map);
      else if (s.type == Shape::Type::Union) occ::fuse(base, tools, out, map);
      if (s.type == Shape::Type::Difference) occ::cut(base, tools, out, map);
      if (s.type == Shape::Type::Intersection) occ::intersect(base, tools, out, map);
      break;
    }
    default: throw inputError(s.where + ": a mesh file cannot be a CSG operand (not there yet)");
  }
  place(out, s.placement);
  return out;
}

// Surface triangles as a discrete gmsh surface, reclassified into a volume; returns
// the volume they enclose (the divergence theorem over the closed surface).
double buildFromSurface(const Shape& s) {
  const TriangleSurface surf = readSurfaceFile(s.path, s.scale);
  requireClosedSurface(surf, s.path);
  double volume = 0;
  for (const auto& t : surf.triangles)
    volume += surf.vertices[t[0]].dot(surf.vertices[t[1]].cross(surf.vertices[t[2]])) / 6;
  const int tag = gmsh::model::addDiscreteEntity(2);
  std::vector<std::size_t> nodeTags(surf.vertices.size());
  std::vector<double> coords;
  for (std::size_t i = 0; i < surf.vertices.size(); ++i) {
    const Vec3 v = s.placement.orientation * surf.vertices[i] + s.placement.position;
    nodeTags[i] = i + 1;
    coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  }
  gmsh::model::mesh::addNodes(2, tag, nodeTags, coords);
  std::vector<std::size_t> tri;
  for (const auto& t : surf.triangles)
    for (int k = 0; k < 3; ++k) tri.push_back(static_cast<std::size_t>(t[k]) + 1);
  gmsh::model::mesh::addElementsByType(tag, 2, {}, tri);
  // Split the surface into patches at sharp edges (40 degrees) so gmsh can remesh it.
  gmsh::model::mesh::classifySurfaces(40 * M_PI / 180, true, false, M_PI);
  gmsh::model::mesh::createGeometry();
  DimTags surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::vector<int> tags;
  for (const auto& d : surfaces) tags.push_back(d.second);
  const int loop = gmsh::model::geo::addSurfaceLoop(tags);
  gmsh::model::geo::addVolume({loop});
  gmsh::model::geo::synchronize();
  return std::abs(volume);
}

// The volume of the built OpenCASCADE shape (before any meshing).
double occVolume(const DimTags& built) {
  double volume = 0;
  for (const auto& [dim, tag] : built) {
    if (dim != 3) continue;
    double mass = 0;
    gmsh::model::occ::getMass(dim, tag, mass);
    volume += mass;
  }
  return volume;
}

// The tetrahedra of gmsh's current mesh, with the nodes they use, in tag order.
RawTetMesh generatedTetrahedra(const std::string& who) {
  RawTetMesh out;
  std::vector<std::size_t> elementTags, nodeTags;
  gmsh::model::mesh::getElementsByType(4, elementTags, nodeTags);
  if (elementTags.empty())
    throw inputError(who + gmshError("gmsh produced no tetrahedra for this shape (is it closed and "
                                     "larger than mesh_size?)"));
  std::vector<std::size_t> allTags;
  std::vector<double> coords, param;
  gmsh::model::mesh::getNodes(allTags, coords, param, -1, -1, true, false);
  std::map<std::size_t, Vec3> position;
  for (std::size_t i = 0; i < allTags.size(); ++i)
    position[allTags[i]] = Vec3(coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]);
  std::map<std::size_t, int32_t> index;
  for (std::size_t t : nodeTags) index.emplace(t, 0);
  for (auto& [tag, i] : index) {
    i = static_cast<int32_t>(out.nodes.size());
    out.nodes.push_back(position.at(tag));
  }
  for (std::size_t e = 0; e < elementTags.size(); ++e)
    out.elements.push_back({index[nodeTags[4 * e]], index[nodeTags[4 * e + 1]], index[nodeTags[4 * e + 2]],
                            index[nodeTags[4 * e + 3]]});
  return out;
}

}  // namespace

void requireElementEstimate(const std::string& where, double volume, double meshSize, const MeshBudget& budget) {
  const double estimate = kElementsPerCell * volume / (meshSize * meshSize * meshSize);
  if (!(estimate > static_cast<double>(budget.maxElements))) return;
  const double fits = std::cbrt(kElementsPerCell * volume / static_cast<double>(budget.maxElements));
  throw inputError(where + ": body '" + budget.body + "': mesh_size " + shortNumber(meshSize) + " m on its volume of " +
                   shortNumber(volume) + " m^3 makes about " + shortNumber(estimate) + " elements (" +
                   shortNumber(kElementsPerCell) + " x volume / mesh_size^3), over " + budget.limitName + " of " +
                   std::to_string(budget.maxElements) + " elements: give a mesh_size of at least " +
                   shortNumber(fits) + " m or raise limits.max_elements");
}

MeshBudget meshBudget(const Scene& scene, const BodySpec& body, std::size_t elementsBefore) {
  MeshBudget b;
  b.body = body.name;
  const std::size_t total = scene.maxElements > 0 ? scene.maxElements : kDefaultElementBudget;
  b.maxElements = total > elementsBefore ? total - elementsBefore : 0;
  if (scene.maxElements > 0) b.limitName = "limits.max_elements";
  if (elementsBefore > 0)
    b.limitName += " less the " + std::to_string(elementsBefore) + " elements of the bodies before it, that is";
  return b;
}

RawTetMesh meshShape(const Shape& shape, double meshSize, const MeshBudget& budget) {
  if (shape.type == Shape::Type::TetFile) {
    RawTetMesh m = readTetFile(shape.path, shape.scale);
    for (Vec3& x : m.nodes) x = shape.placement.orientation * x + shape.placement.position;
    validateTetMesh(m, shape.path);
    return m;
  }
  static std::mutex gmshMutex;
  std::lock_guard<std::mutex> lock(gmshMutex);
  ensureGmsh();
  gmsh::clear();
  gmsh::model::add("body");
  const std::string who = shape.where + ": body '" + budget.body + "': ";
  try {
    double volume = 0;
    if (shape.type == Shape::Type::SurfaceFile) {
      volume = buildFromSurface(shape);
    } else {
      const DimTags built = buildOcc(shape);
      gmsh::model::occ::synchronize();
      volume = occVolume(built);
    }
    requireElementEstimate(shape.where, volume, meshSize, budget);
    gmsh::option::setNumber("Mesh.MeshSizeMax", meshSize);
    gmsh::option::setNumber("Mesh.MeshSizeMin", 0.2 * meshSize);
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gmsh::model::mesh::generate(3);
  } catch (const Error&) {
    gmsh::clear();
    throw;
  } catch (const std::bad_alloc&) {
    gmsh::clear();
    throw inputError(who + "gmsh ran out of memory meshing this shape: give a larger mesh_size");
  } catch (...) {
    throw inputError(who + gmshError("gmsh could not mesh this shape (a self-intersecting or open "
                                     "surface, or a CSG result with no volume)"));
  }
  RawTetMesh out = generatedTetrahedra(who);
  gmsh::clear();
  validateTetMesh(out, shape.where);
  return out;
}

void validateTetMesh(RawTetMesh& m, const std::string& source) {
  const std::size_t nn = m.nodes.size();
  for (std::size_t e = 0; e < m.elements.size(); ++e)
    for (int32_t n : m.elements[e])
      if (n < 0 || static_cast<std::size_t>(n) >= nn)
        throw inputError(source + ": element " + std::to_string(e + 1) + " refers to node " + std::to_string(n + 1) +
                         ", but the mesh has " + std::to_string(nn) + " nodes");
  std::size_t negative = 0;
  std::vector<double> vol(m.elements.size());
  for (std::size_t e = 0; e < m.elements.size(); ++e) {
    const auto& t = m.elements[e];
    const Vec3 &a = m.nodes[t[0]], &b = m.nodes[t[1]], &c = m.nodes[t[2]], &d = m.nodes[t[3]];
    vol[e] = sim::signedVolume(a, b, c, d);
    double edge = 0;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edge = std::max(edge, (m.nodes[t[i]] - m.nodes[t[j]]).norm());
    // Finite coordinates can still overflow here (a file's 0.1 m at scale: 1e300).
    if (!std::isfinite(vol[e]) || !std::isfinite(edge))
      throw inputError(source + ": element " + std::to_string(e + 1) +
                       " is too large to compute with (its volume or edge length overflows; check the scale)");
    // A regular tet has V = L^3 / (6 sqrt 2) ~ 0.118 L^3; below 1e-6 of that it is a
    // sliver whose beta (eq. 16) is too ill-conditioned to simulate.
    if (!(std::abs(vol[e]) > 1e-6 * 0.118 * edge * edge * edge))
      throw inputError(source + ": element " + std::to_string(e + 1) + " is degenerate (volume " +
                       shortNumber(vol[e]) + " m^3 for longest edge " + shortNumber(edge) + " m)");
    if (vol[e] < 0) ++negative;
  }
  if (negative == m.elements.size()) {
    for (auto& t : m.elements) std::swap(t[2], t[3]);
  } else if (negative > 0) {
    for (std::size_t e = 0; e < m.elements.size(); ++e)
      if (vol[e] < 0)
        throw inputError(source + ": element " + std::to_string(e + 1) +
                         " is inverted (negative volume where the rest of the mesh is positive)");
  }
  // Drop nodes no element uses (mesh files often carry geometry points).
  std::vector<int32_t> remap(nn, -1);
  std::vector<Vec3> kept;
  for (auto& t : m.elements)
    for (int32_t& n : t) {
      if (remap[n] < 0) {
        remap[n] = static_cast<int32_t>(kept.size());
        kept.push_back(m.nodes[n]);
      }
      n = remap[n];
    }
  m.nodes = std::move(kept);
  if (m.elements.empty()) throw inputError(source + ": the mesh has no tetrahedra");
}

}  // namespace fracture::app
