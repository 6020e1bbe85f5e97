#pragma once
// GLSL sources of the OSMesa backend. The fragment shader mirrors shadeSurface() in
// lighting.cpp line for line, so rasterized previews match the ray-traced frames
// (minus ambient occlusion and soft sun-disc sampling).

namespace fracture::render::glsl {

extern const char* const kShadowVertex;
extern const char* const kShadowFragment;
extern const char* const kSurfaceVertex;
extern const char* const kSurfaceFragment;
extern const char* const kBackgroundVertex;
extern const char* const kBackgroundFragment;

}  // namespace fracture::render::glsl
