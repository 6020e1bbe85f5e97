#include "app/scene/material_regions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "sim/error.hpp"

namespace fracture::app {

namespace {

Vec3 toLocal(const Shape& s, const Vec3& p) { return s.placement.orientation.inverse() * (p - s.placement.position); }

// The innermost operand with a material that contains p (p in s's parent frame); "" if none.
std::string operandMaterial(const Shape& s, const Vec3& p) {
  if (s.children.empty()) return "";
  const Vec3 local = toLocal(s, p);
  for (const Shape& child : s.children) {
    if (!containmentDefined(child)) continue;
    const std::string inner = operandMaterial(child, local);
    if (!inner.empty()) return inner;
    if (!child.material.empty() && shapeContains(child, local)) return child.material;
  }
  return "";
}

}  // namespace

bool containmentDefined(const Shape& s) {
  switch (s.type) {
    case Shape::Type::Box:
    case Shape::Type::Sphere:
    case Shape::Type::Cylinder: return true;
    case Shape::Type::Union:
    case Shape::Type::Difference:
    case Shape::Type::Intersection:
      return std::all_of(s.children.begin(), s.children.end(), [](const Shape& c) { return containmentDefined(c); });
    default: return false;
  }
}

bool shapeContains(const Shape& s, const Vec3& p) {
  const Vec3 q = toLocal(s, p);
  switch (s.type) {
    case Shape::Type::Box: return (q.cwiseAbs().array() <= 0.5 * s.size.array()).all();
    case Shape::Type::Sphere: return q.norm() <= s.radius;
    case Shape::Type::Cylinder: return std::abs(q.z()) <= 0.5 * s.height && q.head<2>().norm() <= s.radius;
    case Shape::Type::Union:
      return std::any_of(s.children.begin(), s.children.end(), [&](const Shape& c) { return shapeContains(c, q); });
    case Shape::Type::Intersection:
      return std::all_of(s.children.begin(), s.children.end(), [&](const Shape& c) { return shapeContains(c, q); });
    case Shape::Type::Difference:
      return !s.children.empty() && shapeContains(s.children[0], q) &&
             std::none_of(s.children.begin() + 1, s.children.end(), [&](const Shape& c) { return shapeContains(c, q); });
    default: return false;
  }
}

ElementMaterials assignElementMaterials(const BodySpec& body, const std::vector<Vec3>& nodes,
                                        const std::vector<std::array<int32_t, 4>>& elements,
                                        const std::vector<std::shared_ptr<const sim::SurfaceInside>>& surfaces) {
  // Each element's region (or -1), in parallel: a mesh region costs a pass over its
  // triangles per centroid. Every element is decided alone, so threads change nothing.
  for (std::size_t k = 0; k < body.regions.size(); ++k)
    if (body.regions[k].shape.type == Shape::Type::SurfaceFile && (k >= surfaces.size() || !surfaces[k]))
      throw std::logic_error(body.regions[k].key + ": a mesh region needs its surface (regionSurfaces)");
  std::vector<int32_t> region(elements.size(), -1);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, elements.size(), 256), [&](const auto& range) {
    for (std::size_t e = range.begin(); e < range.end(); ++e) {
      const auto& t = elements[e];
      const Vec3 c = 0.25 * (nodes[t[0]] + nodes[t[1]] + nodes[t[2]] + nodes[t[3]]);
      for (std::size_t k = 0; k < body.regions.size(); ++k) {
        const sim::SurfaceInside* surface = k < surfaces.size() ? surfaces[k].get() : nullptr;
        const Shape& shape = body.regions[k].shape;
        if (surface ? surface->contains(toLocal(shape, c)) : shapeContains(shape, c)) {
          region[e] = static_cast<int32_t>(k);
          break;
        }
      }
    }
  });
  ElementMaterials out;
  out.names.push_back(body.material);
  std::vector<uint8_t> index(elements.size(), 0);
  bool mixed = false;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    std::string name;
    if (region[e] >= 0) {
      name = body.regions[region[e]].material;
    } else {
      const auto& t = elements[e];
      name = operandMaterial(body.shape, 0.25 * (nodes[t[0]] + nodes[t[1]] + nodes[t[2]] + nodes[t[3]]));
    }
    if (name.empty() || name == body.material) continue;
    auto it = std::find(out.names.begin(), out.names.end(), name);
    if (it == out.names.end()) {
      if (out.names.size() == 256)
        throw inputError(body.where + ": body '" + body.name +
                                                    "' uses more than 256 materials (regions and CSG operands)");
      out.names.push_back(name);
      it = out.names.end() - 1;
    }
    index[e] = static_cast<uint8_t>(it - out.names.begin());
    mixed = true;
  }
  if (mixed) out.index = std::move(index);
  return out;
}

}  // namespace fracture::app
