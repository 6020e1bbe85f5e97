#include "render/embree_scene.hpp"

#include <stdexcept>

namespace fracture::render {
namespace {

// Glass is invisible to shadow and occlusion rays: it lets light through, and a
// black shadow under a glass bowl would read as solid.
void ignoreForOcclusion(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

}  // namespace

EmbreeScene::EmbreeScene(RTCDevice device, const RenderGeometry& geometry,
                         const std::vector<uint32_t> (&triangleOf)[2])
    : scene_(rtcNewScene(device)) {
  if (!scene_) throw std::runtime_error("render: embree could not create a scene");
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);  // no leaks through shared crack edges
  for (unsigned g : {kOpaqueGeometry, kGlassGeometry}) {
    if (triangleOf[g].empty()) continue;
    RTCGeometry mesh = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        mesh, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), geometry.vertices.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        mesh, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), triangleOf[g].size()));
    if (!vertices || !indices) {
      rtcReleaseGeometry(mesh);
      throw std::runtime_error("render: embree could not allocate geometry buffers");
    }
    for (size_t v = 0; v < geometry.vertices.size(); ++v) {
      // Unreferenced NaN vertices stay in the buffer; zero them so Embree never sees NaN.
      const Eigen::Vector3f p = geometry.vertices[v].allFinite() ? geometry.vertices[v] : Eigen::Vector3f::Zero();
      vertices[3 * v + 0] = p.x();
      vertices[3 * v + 1] = p.y();
      vertices[3 * v + 2] = p.z();
    }
    for (size_t i = 0; i < triangleOf[g].size(); ++i)
      for (int k = 0; k < 3; ++k) indices[3 * i + k] = geometry.triangles[triangleOf[g][i]][k];
    if (g == kGlassGeometry) rtcSetGeometryOccludedFilterFunction(mesh, ignoreForOcclusion);
    rtcCommitGeometry(mesh);
    rtcAttachGeometryByID(scene_, mesh, g);
    rtcReleaseGeometry(mesh);
  }
  rtcCommitScene(scene_);
}

EmbreeScene::~EmbreeScene() { rtcReleaseScene(scene_); }

}  // namespace fracture::render
