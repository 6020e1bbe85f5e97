// OSMesa (llvmpipe) rasterizer for fast previews: the same meshes, camera and lights
// as the Embree tracer, drawn with OpenGL 3.3 core into an offscreen float
// framebuffer: one shadow-map pass from the sun, one shaded pass, 4x MSAA when more
// than one sample per pixel is asked for. No ambient occlusion.
//
// libOSMesa exports the gl* functions itself (GL_GLEXT_PROTOTYPES); we never link
// libGL. glReadPixels returns rows bottom-up, so they are flipped on readback.

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "render/camera.hpp"
#include "render/lighting.hpp"
#include "render/osmesa_shaders.hpp"
#include "render/render_geometry.hpp"
#include "render/renderer.hpp"

#include <Eigen/Geometry>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

namespace fracture::render {
namespace {

constexpr int kShadowMapSize = 2048;
constexpr int kFloatsPerVertex = 13;  // position 3, normal 3, albedo 3, material 4

GLuint compileShader(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: osmesa shader failed to compile: ") + log);
  }
  return shader;
}

GLuint linkProgram(const char* vertex, const char* fragment) {
  const GLuint program = glCreateProgram();
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertex);
  const GLuint fs = compileShader(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("render: osmesa program failed to link: ") + log);
  }
  return program;
}

Eigen::Matrix4f lookAtMatrix(const Eigen::Vector3f& eye, const Eigen::Vector3f& target, const Eigen::Vector3f& upHint) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f up = std::abs(f.dot(upHint)) > 0.99f ? Eigen::Vector3f::UnitY() : upHint;
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4f orthoMatrix(float halfWidth, float zNear, float zFar) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = m(1, 1) = 1.0f / halfWidth;
  m(2, 2) = -2.0f / (zFar - zNear);
  m(2, 3) = -(zFar + zNear) / (zFar - zNear);
  return m;
}

void setUniform(GLuint program, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());  // Eigen is column-major like GL
}
void setUniform(GLuint program, const char* name, const Eigen::Vector3f& v) {
  glUniform3f(glGetUniformLocation(program, name), v.x(), v.y(), v.z());
}
void setUniform(GLuint program, const char* name, float f) { glUniform1f(glGetUniformLocation(program, name), f); }

// kind: 0 = a mesh, 1 = the floor plane, 2 = a Ground-tagged mesh (checkered like the floor).
void appendVertex(std::vector<float>& out, const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                  const Eigen::Vector3f& albedo, const Material& m, float kind) {
  const float v[kFloatsPerVertex] = {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), albedo.x(), albedo.y(), albedo.z(),
                                     m.roughness, m.specular, m.glassLike ? 1.0f : 0.0f, kind};
  out.insert(out.end(), v, v + kFloatsPerVertex);
}

class OsMesaRenderer final : public Renderer {
 public:
  OsMesaRenderer() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw std::runtime_error("render: OSMesa could not create an OpenGL 3.3 core context");
  }
  ~OsMesaRenderer() override {
    if (glReady_) {
      makeCurrent(std::max(1, width_), std::max(1, height_));
      releaseTargets();
      glDeleteProgram(surfaceProgram_);
      glDeleteProgram(shadowProgram_);
      glDeleteProgram(backgroundProgram_);
      glDeleteBuffers(1, &vbo_);
      glDeleteVertexArrays(1, &vao_);
      glDeleteTextures(1, &shadowTexture_);
      glDeleteFramebuffers(1, &shadowFbo_);
    }
    OSMesaDestroyContext(context_);
  }

  Backend backend() const override { return Backend::OSMesa; }

  Image render(std::span<const SurfaceMesh> meshes, const RenderSettings& settings) override {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    stats_ = {};
    const auto [geometry, camera, lighting] = prepareFrame(meshes, settings);
    makeCurrent(settings.width, settings.height);
    if (!glReady_) initGl();
    const int samples = settings.samplesPerPixel > 1 ? 4 : 1;
    ensureTargets(settings.width, settings.height, samples);

    // Unindexed corners: normals are per corner (crisp creases), so vertices cannot be shared.
    std::vector<float> vertices;
    vertices.reserve((geometry.triangles.size() * 3 + 6) * kFloatsPerVertex);
    // Order: opaque triangles (also drawn into the shadow map), glass, floor.
    for (bool glass : {false, true})
      for (size_t t = 0; t < geometry.triangles.size(); ++t) {
        const Material& m = geometry.materials[geometry.materialSlot[t]];
        if (m.glassLike != glass) continue;
        const float kind = geometry.materialSlot[t] == uint16_t(SurfaceTag::Ground) ? 2.0f : 0.0f;
        for (int k = 0; k < 3; ++k)
          appendVertex(vertices, geometry.vertices[geometry.triangles[t][k]], geometry.cornerNormals[3 * t + k],
                       m.baseColor, m, kind);
      }
    const auto meshVertices = GLsizei(vertices.size() / kFloatsPerVertex);
    GLsizei opaqueVertices = 0;
    for (size_t t = 0; t < geometry.triangles.size(); ++t)
      opaqueVertices += geometry.materials[geometry.materialSlot[t]].glassLike ? 0 : 3;
    if (lighting.groundEnabled) {
      // The floor is a square reaching the fade-out radius; past it only the horizon shows.
      const Material& g = geometry.materials[size_t(SurfaceTag::Ground)];
      const float r = lighting.floorFadeEnd, h = lighting.groundHeight;
      const Eigen::Vector2f c = lighting.sceneCenter.head<2>();
      const Eigen::Vector3f corners[4] = {{c.x() - r, c.y() - r, h}, {c.x() + r, c.y() - r, h},
                                          {c.x() + r, c.y() + r, h}, {c.x() - r, c.y() + r, h}};
      for (int k : {0, 1, 2, 0, 2, 3}) appendVertex(vertices, corners[k], Eigen::Vector3f::UnitZ(), g.baseColor, g, 1.0f);
    }
    const auto allVertices = GLsizei(vertices.size() / kFloatsPerVertex);
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
    const GLsizei stride = kFloatsPerVertex * sizeof(float);
    const int sizes[4] = {3, 3, 3, 4};
    for (int a = 0, offset = 0; a < 4; offset += sizes[a], ++a) {
      glEnableVertexAttribArray(GLuint(a));
      glVertexAttribPointer(GLuint(a), sizes[a], GL_FLOAT, GL_FALSE, stride,
                            reinterpret_cast<const void*>(size_t(offset) * sizeof(float)));
    }
    const auto uploaded = Clock::now();

    // Sun's orthographic view over the scene's bounding sphere.
    const float R = lighting.sceneRadius;
    const Eigen::Matrix4f lightFromWorld =
        orthoMatrix(1.05f * R, 0.5f * R, 4.0f * R) *
        lookAtMatrix(lighting.sceneCenter + 2.0f * R * lighting.sunDirection, lighting.sceneCenter,
                     Eigen::Vector3f::UnitZ());
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
    glViewport(0, 0, kShadowMapSize, kShadowMapSize);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);  // slope-scaled bias: no acne on surfaces lit at grazing angles
    glUseProgram(shadowProgram_);
    setUniform(shadowProgram_, "lightFromWorld", lightFromWorld);
    if (opaqueVertices > 0) glDrawArrays(GL_TRIANGLES, 0, opaqueVertices);  // glass casts no shadow (as in Embree)
    glDisable(GL_POLYGON_OFFSET_FILL);

    const float eyeDistance = (camera.position() - lighting.sceneCenter).norm();
    const Eigen::Matrix4f clipFromWorld =
        camera.glProjection(0.01f * R, eyeDistance + 20.0f * R) * camera.glView();
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    glViewport(0, 0, settings.width, settings.height);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glDisable(GL_DEPTH_TEST);
    glUseProgram(backgroundProgram_);
    setUniform(backgroundProgram_, "worldFromClip", Eigen::Matrix4f(clipFromWorld.inverse()));
    setUniform(backgroundProgram_, "eye", camera.position());
    setUniform(backgroundProgram_, "zenith", lighting.background.zenith);
    setUniform(backgroundProgram_, "horizon", lighting.background.horizon);
    setUniform(backgroundProgram_, "exposure", settings.exposure);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    glEnable(GL_DEPTH_TEST);
    glUseProgram(surfaceProgram_);
    Eigen::Matrix4f toUnit = Eigen::Matrix4f::Identity();
    toUnit.block<3, 3>(0, 0) *= 0.5f;
    toUnit.block<3, 1>(0, 3).setConstant(0.5f);
    setUniform(surfaceProgram_, "clipFromWorld", clipFromWorld);
    setUniform(surfaceProgram_, "shadowFromWorld", Eigen::Matrix4f(toUnit * lightFromWorld));
    setUniform(surfaceProgram_, "shadowTexel", 1.0f / float(kShadowMapSize));
    setUniform(surfaceProgram_, "shadowNormalOffset", 2.0f * (2.1f * R / float(kShadowMapSize)));
    setUniform(surfaceProgram_, "eye", camera.position());
    setUniform(surfaceProgram_, "sunDirection", lighting.sunDirection);
    setUniform(surfaceProgram_, "sunRadiance", lighting.sunRadiance);
    setUniform(surfaceProgram_, "skyRadiance", lighting.skyRadiance);
    // Average sky visibility of open surfaces in the traced frames, so previews are not brighter.
    setUniform(surfaceProgram_, "skyVisible", lighting.ambientOcclusion ? 0.85f : 1.0f);
    setUniform(surfaceProgram_, "zenith", lighting.background.zenith);
    setUniform(surfaceProgram_, "horizon", lighting.background.horizon);
    setUniform(surfaceProgram_, "sceneCenter", lighting.sceneCenter);
    setUniform(surfaceProgram_, "checkerSize", lighting.checkerSize);
    setUniform(surfaceProgram_, "checkerContrast", lighting.checkerContrast);
    setUniform(surfaceProgram_, "floorFadeStart", lighting.floorFadeStart);
    setUniform(surfaceProgram_, "floorFadeEnd", lighting.floorFadeEnd);
    setUniform(surfaceProgram_, "exposure", settings.exposure);
    glUniform1i(glGetUniformLocation(surfaceProgram_, "rolloff"), settings.highlightRolloff ? 1 : 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadowTexture_);
    glUniform1i(glGetUniformLocation(surfaceProgram_, "shadowMap"), 0);
    if (opaqueVertices > 0) glDrawArrays(GL_TRIANGLES, 0, opaqueVertices);
    if (allVertices > meshVertices) glDrawArrays(GL_TRIANGLES, meshVertices, allVertices - meshVertices);  // floor
    if (meshVertices > opaqueVertices) {
      // Glass last, over everything opaque: result = reflection + transmittance * behind.
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glDrawArrays(GL_TRIANGLES, opaqueVertices, meshVertices - opaqueVertices);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }

    if (samples > 1) {  // resolve the multisampled buffer into the single-sample one
      glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
      glBlitFramebuffer(0, 0, settings.width, settings.height, 0, 0, settings.width, settings.height,
                        GL_COLOR_BUFFER_BIT, GL_NEAREST);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, samples > 1 ? resolveFbo_ : drawFbo_);
    std::vector<float> rows(size_t(settings.width) * size_t(settings.height) * 3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, settings.width, settings.height, GL_RGB, GL_FLOAT, rows.data());
    if (const GLenum error = glGetError(); error != GL_NO_ERROR)
      throw std::runtime_error("render: OpenGL error 0x" + std::to_string(error) + " in the osmesa backend");

    Image image(settings.width, settings.height);
    const size_t rowFloats = size_t(settings.width) * 3;
    for (int y = 0; y < settings.height; ++y)  // GL rows are bottom-up
      std::copy_n(rows.data() + size_t(settings.height - 1 - y) * rowFloats, rowFloats, image.pixel(0, y));

    const auto done = Clock::now();
    stats_.trianglesDrawn = geometry.triangles.size();
    stats_.nonFiniteTriangles = geometry.nonFiniteTriangles;
    stats_.degenerateTriangles = geometry.degenerateTriangles;
    stats_.sceneBuildSeconds = std::chrono::duration<double>(uploaded - start).count();
    stats_.drawSeconds = std::chrono::duration<double>(done - uploaded).count();
    return image;
  }

 private:
  void makeCurrent(int width, int height) {
    if (size_t(width) * size_t(height) * 4 > framebuffer_.size()) framebuffer_.resize(size_t(width) * size_t(height) * 4);
    if (!OSMesaMakeCurrent(context_, framebuffer_.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("render: OSMesaMakeCurrent failed for " + std::to_string(width) + "x" +
                               std::to_string(height));
  }

  void initGl() {
    surfaceProgram_ = linkProgram(glsl::kSurfaceVertex, glsl::kSurfaceFragment);
    shadowProgram_ = linkProgram(glsl::kShadowVertex, glsl::kShadowFragment);
    backgroundProgram_ = linkProgram(glsl::kBackgroundVertex, glsl::kBackgroundFragment);
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
    glGenTextures(1, &shadowTexture_);
    glBindTexture(GL_TEXTURE_2D, shadowTexture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowMapSize, kShadowMapSize, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &shadowFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowTexture_, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    checkFramebuffer("shadow map");
    glReady_ = true;
  }

  void ensureTargets(int width, int height, int samples) {
    if (width == width_ && height == height_ && samples == samples_) return;
    releaseTargets();
    width_ = width, height_ = height, samples_ = samples;
    glGenRenderbuffers(2, drawBuffers_);
    glBindRenderbuffer(GL_RENDERBUFFER, drawBuffers_[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_RGBA32F, width, height);
    glBindRenderbuffer(GL_RENDERBUFFER, drawBuffers_[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples > 1 ? samples : 0, GL_DEPTH_COMPONENT24, width, height);
    glGenFramebuffers(1, &drawFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawBuffers_[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, drawBuffers_[1]);
    checkFramebuffer("color buffer");
    glGenRenderbuffers(1, &resolveBuffer_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolveBuffer_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width, height);
    glGenFramebuffers(1, &resolveFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveBuffer_);
    checkFramebuffer("resolve buffer");
  }

  void releaseTargets() {
    if (drawFbo_ == 0) return;
    glDeleteFramebuffers(1, &drawFbo_);
    glDeleteFramebuffers(1, &resolveFbo_);
    glDeleteRenderbuffers(2, drawBuffers_);
    glDeleteRenderbuffers(1, &resolveBuffer_);
    drawFbo_ = resolveFbo_ = resolveBuffer_ = 0;
  }

  static void checkFramebuffer(const char* what) {
    if (const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER); status != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(std::string("render: osmesa ") + what + " framebuffer incomplete (status " +
                               std::to_string(status) + ")");
  }

  OSMesaContext context_ = nullptr;
  std::vector<uint8_t> framebuffer_;  // OSMesa's default framebuffer; we draw into FBOs
  bool glReady_ = false;
  GLuint surfaceProgram_ = 0, shadowProgram_ = 0, backgroundProgram_ = 0;
  GLuint vao_ = 0, vbo_ = 0, shadowTexture_ = 0, shadowFbo_ = 0;
  GLuint drawFbo_ = 0, resolveFbo_ = 0, drawBuffers_[2] = {0, 0}, resolveBuffer_ = 0;
  int width_ = 0, height_ = 0, samples_ = 0;
};

}  // namespace

std::unique_ptr<Renderer> makeOsMesaRenderer() { return std::make_unique<OsMesaRenderer>(); }

}  // namespace fracture::render
