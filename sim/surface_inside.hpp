#pragma once
// Whether a point lies inside a closed, consistently oriented triangle surface (a body's
// mesh region, app/scene/material_regions.hpp), by its generalised winding number
// (Jacobson, Kavan and Sorkine-Hornung, SIGGRAPH 2013): w(p) = sum over the triangles of
// the solid angle each subtends at p, over 4 pi, each solid angle by Van Oosterom and
// Strackee's formula (IEEE Trans. Biomed. Eng. 1983), tan(Omega / 2) = a . (b x c) /
// (|a||b||c| + (a . b)|c| + (b . c)|a| + (c . a)|b|) with a, b, c the corners minus p.
// For a closed surface w is 1 inside and 0 outside; rounding moves it by far less than
// 1/2 anywhere off the surface (each term is a continuous atan2 except on its own
// triangle), so "inside" is w > 1/2 with no tie to break there. The tie rule is only for
// points on the surface, where one term's sign is undefined: a point within
// tolerance() of a triangle counts as inside (boundary included, as a box or sphere
// region includes its boundary).
// Hand-written, not from a library in the stack: FCL (collide/) answers distance and
// collision between surfaces, not containment in a triangle mesh; Embree is optional in
// the build (render/ only, FRACTURE_WITH_EMBREE), traces single-precision rays, and ray
// parity would still need a rule for rays through edges and vertices; collide's
// TriangleMeshDistance signs by the nearest triangle only within a reach.
// Cost: one atan2 per triangle per point inside the bounding box (no hierarchy: a
// region mesh has hundreds to a few thousand triangles, tested once per element at load),
// about 17 ns of CPU per triangle (bench/bench_surface_inside.cpp).
#include <array>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::sim {

class SurfaceInside {
public:
  /// The surface must be closed and counter-clockwise seen from outside (the app checks
  /// with requireClosedSurface and requireOutwardSurface); coordinates in its frame, m.
  SurfaceInside(const std::vector<Vec3>& vertices, const std::vector<std::array<int32_t, 3>>& triangles);

  /// Sum of the triangles' solid angles at p over 4 pi: 1 inside, 0 outside (off the surface).
  double windingNumber(const Vec3& p) const;
  /// p within tolerance() of a triangle, or windingNumber(p) > 1/2.
  bool contains(const Vec3& p) const;
  /// 1e-9 of the bounding box's diagonal, m: "on the surface" within rounding of the
  /// coordinates as read, far below any element size.
  double tolerance() const { return tolerance_; }

private:
  bool onSurface(const Vec3& p) const;

  std::vector<std::array<Vec3, 3>> triangles_;  // zero-area triangles dropped (they subtend nothing)
  std::vector<double> doubleArea_;                    // |(b - a) x (c - a)| per triangle
  Vec3 lo_, hi_;                                 // bounding box
  double tolerance_ = 0;
};

}  // namespace fracture::sim
