#include "render/osmesa_shaders.hpp"

namespace fracture::render::glsl {

const char* const kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 lightFromWorld;
void main() { gl_Position = lightFromWorld * vec4(position, 1.0); }
)";

const char* const kShadowFragment = R"(#version 330 core
void main() {}
)";

const char* const kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo;
layout(location = 3) in vec4 material;  // roughness, specular, glassLike, kind (see appendVertex)
uniform mat4 clipFromWorld;
out vec3 worldPosition;
out vec3 worldNormal;
out vec3 baseAlbedo;
flat out vec4 materialParams;
void main() {
  worldPosition = position;
  worldNormal = normal;
  baseAlbedo = albedo;
  materialParams = material;
  gl_Position = clipFromWorld * vec4(position, 1.0);
}
)";

// Uniform names follow ResolvedLighting (lighting.hpp).
const char* const kSurfaceFragment = R"(#version 330 core
in vec3 worldPosition;
in vec3 worldNormal;
in vec3 baseAlbedo;
flat in vec4 materialParams;
uniform vec3 eye;
uniform vec3 sunDirection;
uniform vec3 sunRadiance;
uniform vec3 skyRadiance;
uniform float skyVisible;  // no occlusion rays here: a constant stand-in for AO
uniform vec3 zenith;
uniform vec3 horizon;
uniform vec3 sceneCenter;
uniform float checkerSize;
uniform float checkerContrast;
uniform float floorFadeStart;
uniform float floorFadeEnd;
uniform float exposure;
uniform bool rolloff;
uniform mat4 shadowFromWorld;  // to [0,1]^3 shadow-map coordinates
uniform sampler2DShadow shadowMap;
uniform float shadowTexel;
uniform float shadowNormalOffset;  // m; lookups start off the surface: no acne
out vec4 fragColor;

vec3 backgroundRadiance(vec3 d) {
  float t = sqrt(clamp(d.z, 0.0, 1.0));
  return (1.0 - t) * horizon + t * zenith;
}

float sunVisibility(vec3 p, vec3 ng) {
  if (dot(ng, sunDirection) <= 0.0) return 0.0;
  vec4 s = shadowFromWorld * vec4(p + shadowNormalOffset * ng, 1.0);
  if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0))) || s.z > 1.0) return 1.0;
  // 4x4 percentage-closer filter for a soft edge like the sun's disc.
  float lit = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      lit += texture(shadowMap, vec3(s.xy + (vec2(i, j) - 1.5) * shadowTexel, s.z));
  return lit / 16.0;
}

void main() {
  vec3 toViewer = normalize(eye - worldPosition);
  vec3 ng = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
  if (dot(ng, toViewer) < 0.0) ng = -ng;
  vec3 n = normalize(worldNormal);
  if (dot(n, ng) < 0.0) n = -n;
  if (dot(n, toViewer) <= 0.0) n = ng;
  bool isGround = materialParams.w > 0.5 && materialParams.w < 1.5;  // the floor plane
  bool checkered = materialParams.w > 0.5;                             // floor or Ground-tagged mesh
  vec3 albedo = baseAlbedo;
  if (isGround) ng = n = vec3(0.0, 0.0, eye.z >= worldPosition.z ? 1.0 : -1.0);
  if (checkered) {
    ivec2 cell = ivec2(floor(worldPosition.xy / checkerSize));
    float sgn = ((cell.x + cell.y) & 1) != 0 ? -1.0 : 1.0;
    albedo = baseAlbedo * (1.0 + 0.5 * sgn * checkerContrast);
  }
  float sunVisible = sunVisibility(worldPosition, ng);

  float nDotL = max(dot(n, sunDirection), 0.0);
  float skyShape = 0.7 + 0.3 * n.z;
  float ambient = 0.25 + 0.75 * skyVisible;
  vec3 irradiance = sunRadiance * (nDotL * sunVisible) + skyRadiance * (ambient * skyShape);
  vec3 h = normalize(sunDirection + toViewer);
  float nDotH = max(dot(n, h), 0.0);
  float vDotH = clamp(dot(toViewer, h), 0.0, 1.0);
  float r = clamp(materialParams.x, 0.05, 1.0);
  float e = max(2.0 / (r * r * r * r) - 2.0, 1.0);
  float f0 = clamp(materialParams.y, 0.0, 1.0);
  float fresnel = f0 + (1.0 - f0) * pow(1.0 - vDotH, 5.0);
  float highlight = f0 > 0.0 ? fresnel * (e + 8.0) / (8.0 * 3.14159265) * pow(nDotH, e) * nDotL * sunVisible : 0.0;
  vec3 radiance;
  float alpha = 1.0;
  if (materialParams.z < 0.5) {
    radiance = albedo * irradiance + sunRadiance * highlight;
  } else {
    // glassInterface() of lighting.cpp; blended over what lies behind with
    // dst * alpha (one scalar transmittance: no per-channel blending in one pass).
    float nDotV = clamp(dot(n, toViewer), 0.0, 1.0);
    float reflectance = 0.04 + 0.96 * pow(1.0 - nDotV, 5.0);
    vec3 tint = vec3(0.65) + 0.35 * albedo;
    vec3 reflected = 2.0 * dot(n, toViewer) * n - toViewer;
    float glassHighlight = (e + 8.0) / (8.0 * 3.14159265) * pow(nDotH, e) * nDotL;
    radiance = reflectance * backgroundRadiance(reflected) + 0.04 * glassHighlight * sunRadiance;
    alpha = (1.0 - reflectance) * dot(tint, vec3(1.0 / 3.0));
  }
  if (isGround) {
    float d = length(worldPosition.xy - sceneCenter.xy);
    float fade = smoothstep(floorFadeStart, floorFadeEnd, d);
    radiance = mix(radiance, backgroundRadiance(vec3(1.0, 0.0, 0.0)), fade);
  }
  vec3 c = radiance * exposure;
  // highlightRolloff() of lighting.cpp. Applied per sample, before the MSAA resolve.
  if (rolloff) c = mix(c, 0.8 + 0.2 * (1.0 - exp(-(c - 0.8) / 0.2)), step(0.8, c));
  fragColor = vec4(c, alpha);
}
)";

// A full-screen triangle at the far plane whose colour is the sky along each pixel's ray.
const char* const kBackgroundVertex = R"(#version 330 core
out vec2 ndc;
void main() {
  vec2 corner = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  ndc = corner;
  gl_Position = vec4(corner, 1.0, 1.0);
}
)";

const char* const kBackgroundFragment = R"(#version 330 core
in vec2 ndc;
uniform mat4 worldFromClip;
uniform vec3 eye;
uniform vec3 zenith;
uniform vec3 horizon;
uniform float exposure;
out vec4 fragColor;
void main() {
  vec4 farPoint = worldFromClip * vec4(ndc, 1.0, 1.0);
  vec3 d = normalize(farPoint.xyz / farPoint.w - eye);
  float t = sqrt(clamp(d.z, 0.0, 1.0));
  fragColor = vec4(((1.0 - t) * horizon + t * zenith) * exposure, 1.0);
}
)";

}  // namespace fracture::render::glsl
