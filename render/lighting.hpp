#pragma once
// The lighting model both backends share, so a preview from OSMesa looks like the
// Embree frame: a sun (with a disc for soft shadows), a sky dome whose light is
// occluded by nearby geometry, a background gradient, and a checkered floor that fades
// into the horizon. All colours are linear RGB.

#include "render/render_settings.hpp"
#include "render/surface_mesh.hpp"

#include <Eigen/Core>

namespace fracture::render {

// Settings with every "0 = derive from the look extent" resolved. Nothing here depends
// on the frame's geometry, only on the settings and the camera, so a fixed camera
// gives the same lighting, floor and fog in every frame of an animation.
struct ResolvedLighting {
  Eigen::Vector3f sunDirection;  // unit, towards the sun
  Eigen::Vector3f sunRadiance;   // color * intensity
  float sunCosRadius;            // cos of the disc's angular radius
  Eigen::Vector3f skyRadiance;   // color * intensity
  bool ambientOcclusion;
  float aoDistance;              // m
  float sceneRadius;             // m, > 0: the look radius (LookExtent)
  Eigen::Vector3f sceneCenter;   // world, m: the look centre
  bool groundEnabled;
  float groundHeight;            // m
  float checkerSize;             // m
  float checkerContrast;
  float floorFadeStart, floorFadeEnd;  // m from the scene centre (xy) where the floor melts into the horizon
  Background background;
};

// settings.look if its radius is > 0, else the one derived from `camera` (the resolved
// camera of the frame: resolveCameraSettings()).
LookExtent resolveLookExtent(const RenderSettings& settings, const CameraSettings& camera);
ResolvedLighting resolveLighting(const RenderSettings& settings, const CameraSettings& camera);

// Offset of a secondary ray's origin off the surface at `x_world`, m: relative to the
// look radius and to the point's distance from the origin, because float spacing grows
// with magnitude (no acne on a chip far from the origin, nor on a scene far from it).
inline float rayOffset(const ResolvedLighting& lighting, const Eigen::Vector3f& x_world) {
  return 2e-5f * lighting.sceneRadius + 4e-6f * x_world.norm();
}

// Colour of the sky seen along a unit direction.
Eigen::Vector3f backgroundRadiance(const ResolvedLighting& lighting, const Eigen::Vector3f& direction);

// Floor albedo at a world point on the ground plane (checker of two tones).
Eigen::Vector3f groundAlbedo(const ResolvedLighting& lighting, const Material& ground, const Eigen::Vector3f& x_world);

// 0 near the scene, 1 far away: how much of the floor colour is replaced by the horizon.
float floorFade(const ResolvedLighting& lighting, const Eigen::Vector3f& x_world);

// Outgoing radiance of an opaque surface point (glass goes through glassInterface).
// normal      unit shading normal, facing the viewer
// toViewer    unit, from the point towards the eye
// sunVisible  fraction of the sun disc seen (0..1, from shadow rays)
// skyVisible  fraction of the sky hemisphere seen (0..1, from occlusion rays)
Eigen::Vector3f shadeSurface(const ResolvedLighting& lighting, const Material& material,
                             const Eigen::Vector3f& albedo, const Eigen::Vector3f& normal,
                             const Eigen::Vector3f& toViewer, float sunVisible, float skyVisible);

// One crossing of a glass-like surface (Material::glassLike): returns the radiance it
// reflects (sky by Schlick's Fresnel, F0 = 0.04, plus the sun's highlight) and sets
// `transmittance`, the per-channel fraction of what lies behind that shows through.
// Rays continue straight: for thin walls (a bowl, a pane) the in and out refractions
// cancel, so only the small sideways shift is lost.
Eigen::Vector3f glassInterface(const ResolvedLighting& lighting, const Material& material,
                               const Eigen::Vector3f& normal, const Eigen::Vector3f& toViewer,
                               Eigen::Vector3f& transmittance);

// Identity below 0.8, then an exponential shoulder that approaches 1 (per channel).
float highlightRolloff(float linear);

// Blinn-Phong exponent of a roughness (the usual 2 / r^4 - 2 mapping).
float specularExponent(float roughness);

}  // namespace fracture::render
