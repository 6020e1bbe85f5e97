#pragma once
// Plain settings for one rendered frame. Every default is chosen to look good on a
// scene of any size: lengths that depend on scale (AO distance, checker size, floor
// fade, the sun's shadow frustum) default to 0 = "derive from the look extent"
// (LookExtent below), which comes from the camera, never from the frame's geometry:
// with a fixed camera the floor, its checker and the fog do not change between frames
// of an animation however far a chip flies (docs/render.md, "The look is fixed").

#include "render/surface_mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <vector>

namespace fracture::render {

enum class Backend { Embree, OSMesa };

struct CameraSettings {
  // Auto: frame the meshes' bounds each frame with defaultCamera(). For an animation
  // prefer Manual with a camera computed once (else the view follows flying debris).
  enum class Mode { Auto, Manual } mode = Mode::Auto;
  Eigen::Vector3f position{1.0f, -2.0f, 1.2f};  // world, m
  Eigen::Vector3f lookAt{0.0f, 0.0f, 0.0f};     // world, m
  Eigen::Vector3f up{0.0f, 0.0f, 1.0f};         // world; z is up
  float verticalFovDegrees = 35.0f;
};

struct SunLight {
  Eigen::Vector3f direction{-0.15f, -0.60f, 0.78f};  // towards the sun, world (normalized on use)
  Eigen::Vector3f color{1.0f, 0.95f, 0.88f};        // linear RGB
  float intensity = 1.05f;                          // irradiance scale on a facing surface
  float angularRadiusDegrees = 2.5f;                // > 0 gives soft shadow edges
};

struct SkyLight {
  Eigen::Vector3f color{0.62f, 0.74f, 1.0f};  // linear RGB
  float intensity = 0.5f;
  bool ambientOcclusion = true;
  float aoDistance = 0.0f;  // m; 0 = 0.6 x the look radius
  int aoSamples = 2;        // occlusion rays per camera sample (Embree), 1..8
};

struct Material {
  Eigen::Vector3f baseColor{0.8f, 0.8f, 0.8f};  // linear RGB albedo
  float roughness = 0.6f;                       // 0 = mirror-like highlight, 1 = matte
  float specular = 0.25f;                       // highlight strength
  // Glass-like look: Fresnel sky reflection over a dim tinted body. No refraction is
  // traced (the frame budget is spent on shadows); it reads as glass at preview scale.
  bool glassLike = false;
};

struct GroundSettings {
  bool enabled = true;
  float height = 0.0f;          // the plane z = height, m
  float checkerSize = 0.0f;     // m; 0 = about half the look radius (1-2-5 steps)
  float checkerContrast = 0.10f; // relative albedo change between squares
};

struct Background {
  Eigen::Vector3f zenith{0.18f, 0.30f, 0.55f};   // linear RGB straight up
  Eigen::Vector3f horizon{0.50f, 0.55f, 0.62f};  // linear RGB at the horizon (floor fades into it)
};

// The sphere that sets the scene's scale-dependent lengths. radius 0 = derive it from
// the camera: centred on its look-at point, radius = the half height of the view
// there (with the 12% margin defaultCamera() leaves), so an automatic camera framed on
// some bounds gives about those bounds' radius. Set it (with a Manual camera) to keep
// the look of several shots the same.
struct LookExtent {
  Eigen::Vector3f center{0.0f, 0.0f, 0.0f};  // world, m; used only when radius > 0
  float radius = 0.0f;                       // m
};

struct RenderSettings {
  int width = 1280;
  int height = 720;
  int samplesPerPixel = 16;  // Embree: stratified samples; OSMesa: >1 means 4x MSAA
  CameraSettings camera;
  SunLight sun;
  SkyLight sky;
  GroundSettings ground;
  Background background;
  LookExtent look;
  float exposure = 1.0f;  // linear multiplier before the sRGB encode
  // Above 0.8 values roll off smoothly towards 1 instead of clipping, so a sunlit
  // white face keeps its shape.
  bool highlightRolloff = true;

  // Indexed by SurfaceTag. Fracture faces are a warm raw colour so cracks stand out.
  std::array<Material, kSurfaceTagCount> tagMaterials = {
      Material{{0.54f, 0.56f, 0.60f}, 0.35f, 0.04f, false},  // Outer
      Material{{0.80f, 0.38f, 0.14f}, 0.9f, 0.02f, false},   // Fracture
      Material{{0.30f, 0.33f, 0.40f}, 0.5f, 0.04f, false},   // Obstacle
      Material{{0.42f, 0.42f, 0.40f}, 1.0f, 0.0f, false},    // Ground
  };
  // SurfaceMesh::material indexes this; a body material replaces the Outer and Obstacle
  // materials of that mesh. Fracture faces always use the Fracture tag material.
  std::vector<Material> bodyMaterials;

  float creaseAngleDegrees = 35.0f;  // normals are averaged only across smaller angles
  bool flatFractureFaces = true;     // crisp facets on crack surfaces
  Backend backend = Backend::Embree; // used by makeRenderer(settings)
};

}  // namespace fracture::render
