#include "render/lighting.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fracture::render {
namespace {

// Checker squares in 1-2-5 steps (0.01, 0.02, 0.05, 0.1 m ...) so sizes read as round
// numbers to the viewer.
float niceLength(float target) {
  const float decade = std::pow(10.0f, std::floor(std::log10(target)));
  const float mantissa = target / decade;
  return decade * (mantissa < 1.5f ? 1.0f : mantissa < 3.5f ? 2.0f : mantissa < 7.5f ? 5.0f : 10.0f);
}

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

}  // namespace

float highlightRolloff(float x) {
  constexpr float knee = 0.8f, room = 1.0f - knee;
  return x <= knee ? x : knee + room * (1.0f - std::exp(-(x - knee) / room));
}

Eigen::Vector3f glassInterface(const ResolvedLighting& lighting, const Material& material,
                               const Eigen::Vector3f& normal, const Eigen::Vector3f& toViewer,
                               Eigen::Vector3f& transmittance) {
  const float nDotV = std::clamp(normal.dot(toViewer), 0.0f, 1.0f);
  const float m = 1.0f - nDotV, m2 = m * m;
  const float reflectance = 0.04f + 0.96f * (m2 * m2 * m);
  // A third of the body colour per crossing: a bowl (4 crossings) reads clearly
  // tinted without going dark.
  const Eigen::Vector3f tint = Eigen::Vector3f::Constant(0.65f) + 0.35f * material.baseColor;
  transmittance = (1.0f - reflectance) * tint;
  const Eigen::Vector3f reflected = 2.0f * normal.dot(toViewer) * normal - toViewer;
  const Eigen::Vector3f& l = lighting.sunDirection;
  const Eigen::Vector3f h = (l + toViewer).normalized();
  const float e = specularExponent(material.roughness);
  const float highlight = (e + 8.0f) / (8.0f * std::numbers::pi_v<float>) *
                          std::pow(std::max(normal.dot(h), 0.0f), e) * std::max(normal.dot(l), 0.0f);
  return reflectance * backgroundRadiance(lighting, reflected) + (0.04f * highlight) * lighting.sunRadiance;
}

float specularExponent(float roughness) {
  const float r = std::clamp(roughness, 0.05f, 1.0f);
  return std::max(2.0f / (r * r * r * r) - 2.0f, 1.0f);
}

LookExtent resolveLookExtent(const RenderSettings& settings, const CameraSettings& camera) {
  if (settings.look.radius > 0.0f && std::isfinite(settings.look.radius) && settings.look.center.allFinite())
    return settings.look;
  // The half height of the view at the look-at point, with defaultCamera()'s 12% margin:
  // for a camera framed on a bounding sphere this is about that sphere's radius.
  const float fov = std::clamp(camera.verticalFovDegrees, 1.0f, 170.0f) * std::numbers::pi_v<float> / 180.0f;
  const float radius = (camera.position - camera.lookAt).norm() * 0.88f * std::tan(0.5f * fov);
  return {camera.lookAt, std::isfinite(radius) && radius > 0.0f ? radius : 1.0f};
}

ResolvedLighting resolveLighting(const RenderSettings& settings, const CameraSettings& camera) {
  ResolvedLighting l;
  l.sunDirection = settings.sun.direction.norm() > 0.0f ? settings.sun.direction.normalized()
                                                         : Eigen::Vector3f::UnitZ();
  l.sunRadiance = settings.sun.color * settings.sun.intensity;
  l.sunCosRadius = std::cos(std::clamp(settings.sun.angularRadiusDegrees, 0.0f, 30.0f) *
                            std::numbers::pi_v<float> / 180.0f);
  l.skyRadiance = settings.sky.color * settings.sky.intensity;
  l.ambientOcclusion = settings.sky.ambientOcclusion;
  const LookExtent look = resolveLookExtent(settings, camera);
  l.sceneRadius = look.radius;
  l.sceneCenter = look.center;
  l.aoDistance = settings.sky.aoDistance > 0.0f ? settings.sky.aoDistance : 0.6f * l.sceneRadius;
  l.groundEnabled = settings.ground.enabled;
  l.groundHeight = settings.ground.height;
  l.checkerSize = settings.ground.checkerSize > 0.0f ? settings.ground.checkerSize
                                                     : niceLength(0.5f * l.sceneRadius);
  l.checkerContrast = std::clamp(settings.ground.checkerContrast, 0.0f, 1.0f);
  l.floorFadeStart = 4.0f * l.sceneRadius;
  l.floorFadeEnd = 14.0f * l.sceneRadius;
  l.background = settings.background;
  return l;
}

Eigen::Vector3f backgroundRadiance(const ResolvedLighting& lighting, const Eigen::Vector3f& direction) {
  const float up = std::clamp(direction.z(), 0.0f, 1.0f);
  const float t = std::sqrt(up);  // a wide bright band near the horizon, like a hazy sky
  return (1.0f - t) * lighting.background.horizon + t * lighting.background.zenith;
}

Eigen::Vector3f groundAlbedo(const ResolvedLighting& lighting, const Material& ground, const Eigen::Vector3f& x_world) {
  const auto ix = int64_t(std::floor(x_world.x() / lighting.checkerSize));
  const auto iy = int64_t(std::floor(x_world.y() / lighting.checkerSize));
  const float sign = ((ix + iy) & 1) ? -1.0f : 1.0f;
  return ground.baseColor * (1.0f + 0.5f * sign * lighting.checkerContrast);
}

float floorFade(const ResolvedLighting& lighting, const Eigen::Vector3f& x_world) {
  const float r = (x_world.head<2>() - lighting.sceneCenter.head<2>()).norm();
  return smoothstep(lighting.floorFadeStart, lighting.floorFadeEnd, r);
}

Eigen::Vector3f shadeSurface(const ResolvedLighting& lighting, const Material& material,
                             const Eigen::Vector3f& albedo, const Eigen::Vector3f& normal,
                             const Eigen::Vector3f& toViewer, float sunVisible, float skyVisible) {
  const Eigen::Vector3f& l = lighting.sunDirection;
  const float nDotL = std::max(normal.dot(l), 0.0f);
  // Sky light from above is brighter than the bounce from below.
  const float skyShape = 0.7f + 0.3f * normal.z();
  // A quarter of the sky light arrives even where every occlusion ray is blocked: it
  // stands in for light bounced off nearby surfaces, and keeps low-sample AO noise from
  // punching black holes into shadows.
  const float ambient = 0.25f + 0.75f * skyVisible;
  const Eigen::Vector3f irradiance =
      lighting.sunRadiance * (nDotL * sunVisible) + lighting.skyRadiance * (ambient * skyShape);

  const Eigen::Vector3f h = (l + toViewer).normalized();
  const float nDotH = std::max(normal.dot(h), 0.0f);
  const float vDotH = std::clamp(toViewer.dot(h), 0.0f, 1.0f);
  const float e = specularExponent(material.roughness);
  const float f0 = std::clamp(material.specular, 0.0f, 1.0f);
  const float m = 1.0f - vDotH, m2 = m * m;
  const float fresnel = f0 + (1.0f - f0) * (m2 * m2 * m);
  // Normalized Blinn-Phong so rough materials do not glow and smooth ones get a
  // small bright highlight.
  const float highlight = f0 > 0.0f ? fresnel * (e + 8.0f) / (8.0f * std::numbers::pi_v<float>) *
                                          std::pow(nDotH, e) * nDotL * sunVisible
                                    : 0.0f;

  return albedo.cwiseProduct(irradiance) + lighting.sunRadiance * highlight;
}

}  // namespace fracture::render
