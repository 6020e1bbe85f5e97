#pragma once
// The point of a triangle closest to a point (Ericson, Real-Time Collision Detection,
// sec. 5.1.5: the Voronoi regions of the vertices, then the edges, then the face), with
// its barycentric weights. Used by the toughness field's surface factor (interpolates
// vertex values with the weights) and by mesh obstacles' distance queries
// (collide/triangle_mesh_distance, the point). The triangle must not be degenerate.
#include "sim/tet_mesh.hpp"

namespace fracture::sim {

struct TriangleClosestPoint {
  Vec3 point;    // m
  Vec3 weights;  // barycentric on (a, b, c), summing to 1
};

TriangleClosestPoint closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace fracture::sim
