#pragma once
// The Embree scene of one frame: opaque and glass triangles as two geometries, so
// shadow and occlusion rays can pass through glass. Internal to the Embree backend.

#include "render/render_geometry.hpp"

#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

namespace fracture::render {

// Geometry ids in the Embree scene; primitive ids index triangleOf[id].
enum EmbreeGeometryId : unsigned { kOpaqueGeometry = 0, kGlassGeometry = 1 };

class EmbreeScene {
 public:
  // triangleOf[g] lists the RenderGeometry triangles of Embree geometry g. Rebuilt
  // from scratch every frame (the topology changes as bodies crack).
  EmbreeScene(RTCDevice device, const RenderGeometry& geometry, const std::vector<uint32_t> (&triangleOf)[2]);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  RTCScene get() const { return scene_; }

 private:
  RTCScene scene_;
};

}  // namespace fracture::render
