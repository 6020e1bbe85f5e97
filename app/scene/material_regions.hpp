#pragma once
// Which material each element of a body is made of (issue 17's bodies of several
// materials): the first of the body's `regions:` (boxes, spheres, cylinders, closed
// triangle surfaces: sim/surface_inside.hpp) that contains the element's centroid,
// else the innermost CSG operand naming a `material:` that contains it, else the
// body's `material:`. Centroids decide, in the body's frame, before placement.
// The mesh follows CSG operands' faces: a union whose operands name materials is split
// by gmsh's fragments, not fused (app/mesh_io/meshing.cpp), so an operand's elements lie
// inside it and its centroid test is exact. Regions are not cut into the mesh: their
// boundaries are as jagged as the elements that straddle them, unless the mesher puts
// element faces there (mesher: structured on its grid; README, scene format).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/scene/scene.hpp"
#include "sim/surface_inside.hpp"

namespace fracture::app {

// True when shapeContains() can answer for `shape`: boxes, spheres, cylinders and CSG
// trees of them (not bowls or mesh files).
bool containmentDefined(const Shape& shape);
// Whether point p, given in the frame `shape` is placed in (its parent's, or the
// body's), lies in the shape (boundary included).
bool shapeContains(const Shape& shape, const Vec3& p);

struct ElementMaterials {
  std::vector<std::string> names;  // [0] the body's material, then the others in order of first use
  std::vector<uint8_t> index;      // per element into `names`; empty when all are names[0]
};
// `nodes` in the body's frame (as meshed, before the body's placement). `surfaces`: one
// per region, the inside test of a mesh region (in its shape's frame) and null for the
// others (app/mesh_io/region_surfaces.hpp); empty when the body has no mesh region.
// Elements are tested in parallel, each on its own, so the answer is the same bits for
// any number of threads.
ElementMaterials assignElementMaterials(const BodySpec& body, const std::vector<Vec3>& nodes,
                                        const std::vector<std::array<int32_t, 4>>& elements,
                                        const std::vector<std::shared_ptr<const sim::SurfaceInside>>& surfaces = {});

}  // namespace fracture::app
