#include "render/render_geometry.hpp"

#include "render/shading_normals.hpp"

#include <Eigen/Geometry>

#include <stdexcept>
#include <string>
#include <utility>

namespace fracture::render {

RenderGeometry buildRenderGeometry(std::span<const SurfaceMesh> meshes, const RenderSettings& settings) {
  RenderGeometry geometry;
  geometry.materials.assign(settings.tagMaterials.begin(), settings.tagMaterials.end());
  geometry.materials.insert(geometry.materials.end(), settings.bodyMaterials.begin(),
                            settings.bodyMaterials.end());
  const SurfaceTag fractureTag = SurfaceTag::Fracture;

  for (size_t m = 0; m < meshes.size(); ++m) {
    const SurfaceMesh& mesh = meshes[m];
    if (mesh.tags.size() != mesh.triangles.size())
      throw std::invalid_argument("render: mesh " + std::to_string(m) + " has " +
                                  std::to_string(mesh.triangles.size()) + " triangles but " +
                                  std::to_string(mesh.tags.size()) + " tags");
    if (!mesh.faceMaterial.empty() && mesh.faceMaterial.size() != mesh.triangles.size())
      throw std::invalid_argument("render: mesh " + std::to_string(m) + " has " +
                                  std::to_string(mesh.triangles.size()) + " triangles but " +
                                  std::to_string(mesh.faceMaterial.size()) + " face materials");
    std::vector<std::array<uint32_t, 3>> kept;
    std::vector<SurfaceTag> keptTags;
    std::vector<int> keptMaterial;  // the body material slot of each kept face
    kept.reserve(mesh.triangles.size());
    keptTags.reserve(mesh.triangles.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      for (uint32_t v : tri)
        if (v >= mesh.positions.size())
          throw std::invalid_argument("render: mesh " + std::to_string(m) + " triangle " +
                                      std::to_string(t) + " uses vertex " + std::to_string(v) +
                                      " of " + std::to_string(mesh.positions.size()));
      const Eigen::Vector3f& a = mesh.positions[tri[0]];
      const Eigen::Vector3f& b = mesh.positions[tri[1]];
      const Eigen::Vector3f& c = mesh.positions[tri[2]];
      if (!a.allFinite() || !b.allFinite() || !c.allFinite()) {
        ++geometry.nonFiniteTriangles;
        continue;
      }
      const float area2 = (b - a).cross(c - a).norm();
      if (!(area2 > 0.0f) || !std::isfinite(area2)) {
        ++geometry.degenerateTriangles;
        continue;
      }
      kept.push_back(tri);
      keptTags.push_back(mesh.tags[t]);
      keptMaterial.push_back(mesh.faceMaterial.empty() ? mesh.material : mesh.faceMaterial[t]);
    }

    const auto base = uint32_t(geometry.vertices.size());
    geometry.vertices.insert(geometry.vertices.end(), mesh.positions.begin(), mesh.positions.end());
    const std::vector<Eigen::Vector3f> normals =
        computeCornerNormals(mesh.positions, kept, keptTags, settings.creaseAngleDegrees,
                             settings.flatFractureFaces ? &fractureTag : nullptr);
    geometry.cornerNormals.insert(geometry.cornerNormals.end(), normals.begin(), normals.end());

    for (size_t t = 0; t < kept.size(); ++t) {
      const SurfaceTag tag = keptTags[t];
      const int body = keptMaterial[t];
      const bool hasBody = body >= 0 && size_t(body) < settings.bodyMaterials.size();
      const bool useBody = hasBody && (tag == SurfaceTag::Outer || tag == SurfaceTag::Obstacle);
      geometry.materialSlot.push_back(uint16_t(useBody ? kSurfaceTagCount + body : int(tag)));
      geometry.triangles.push_back({kept[t][0] + base, kept[t][1] + base, kept[t][2] + base});
      for (uint32_t v : kept[t]) geometry.bounds.extend(mesh.positions[v]);
    }
  }
  return geometry;
}

PreparedFrame prepareFrame(std::span<const SurfaceMesh> meshes, const RenderSettings& settings) {
  RenderGeometry geometry = buildRenderGeometry(meshes, settings);
  // Only an Auto camera looks at the geometry; the lighting looks at the camera alone.
  const CameraSettings camera = resolveCameraSettings(settings, geometry.bounds);
  return {std::move(geometry), Camera(camera, settings.width, settings.height), resolveLighting(settings, camera)};
}

}  // namespace fracture::render
