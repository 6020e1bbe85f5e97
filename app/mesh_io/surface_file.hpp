#pragma once
// Closed triangle surfaces from STL (ASCII or binary) and OBJ files.
#include <array>
#include <string>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::app {

struct TriangleSurface {
  std::vector<sim::Vec3> vertices;             // m (after scale), coincident points welded
  std::vector<std::array<int32_t, 3>> triangles;
};

// Throws Error(Input) naming the file (and line, for text formats) on malformed input.
TriangleSurface readSurfaceFile(const std::string& path, double scale);
// Every edge must be shared by exactly two triangles with opposite directions (a
// closed, consistently oriented surface); otherwise names the first bad edge.
void requireClosedSurface(const TriangleSurface& s, const std::string& path);
// The volume a closed surface encloses, m^3: sum over triangles of a . (b x c) / 6,
// positive when the triangles wind counter-clockwise seen from outside.
double signedVolume(const TriangleSurface& s);
// A closed surface whose signed volume is not positive is inside out (its normals point
// in, so contact would push bodies into it): refused, saying so.
void requireOutwardSurface(const TriangleSurface& s, const std::string& path);

}  // namespace fracture::app
