#pragma once
// The meshes of one frame, validated and flattened into a single triangle list that
// both backends draw: materials resolved per triangle, shading normals per corner.

#include "render/camera.hpp"
#include "render/lighting.hpp"
#include "render/render_settings.hpp"
#include "render/surface_mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace fracture::render {

struct RenderGeometry {
  std::vector<Eigen::Vector3f> vertices;               // world, m
  std::vector<std::array<uint32_t, 3>> triangles;      // into vertices
  std::vector<Eigen::Vector3f> cornerNormals;          // 3 per triangle, unit, world
  std::vector<uint16_t> materialSlot;                  // per triangle, into materials
  std::vector<Material> materials;                     // tag materials, then body materials
  Bounds bounds;                                       // of the kept triangles
  size_t nonFiniteTriangles = 0;  // skipped: a vertex is NaN or inf
  size_t degenerateTriangles = 0; // skipped: zero area (no normal to shade with)
};

// Throws std::invalid_argument for malformed meshes (index out of range, tags not one
// per triangle): those are bugs in the caller, not physics. Material indices outside
// settings.bodyMaterials fall back to the tag materials.
RenderGeometry buildRenderGeometry(std::span<const SurfaceMesh> meshes, const RenderSettings& settings);

// What both backends resolve before they draw a frame: the geometry, the camera (fitted
// to the geometry's bounds only in Auto mode) and the lighting, floor and fog, which
// follow the camera and never the geometry (so a fixed camera gives the same floor in
// every frame, and either backend frames and lights a frame the same way).
struct PreparedFrame {
  RenderGeometry geometry;
  Camera camera;
  ResolvedLighting lighting;
};
PreparedFrame prepareFrame(std::span<const SurfaceMesh> meshes, const RenderSettings& settings);

}  // namespace fracture::render
