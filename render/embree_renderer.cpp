// Embree 3 path tracer-lite: primary rays, soft sun shadows, sky occlusion, stratified
// antialiasing. Rays travel in packets of 8 horizontally adjacent pixels (rtcIntersect8
// / rtcOccluded8, about 3x faster than single rays here, docs/design.md, Libraries);
// each packet lane keeps its own per-pixel random numbers, so the image does not depend on tiling
// or thread count.
//
// Cost per frame: the BVH is rebuilt from scratch every call (the topology changes as
// bodies crack), ~30 ms per 100k triangles on 2 cores (bench_render); tracing is
// spp x (1 camera + 1 shadow + aoSamples occlusion) rays per pixel, plus one ray per
// glass surface crossed.

#include "render/camera.hpp"
#include "render/embree_scene.hpp"
#include "render/lighting.hpp"
#include "render/render_geometry.hpp"
#include "render/renderer.hpp"
#include "render/sampling.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace fracture::render {
namespace {

constexpr int kPacket = 8;
constexpr int kTileWidth = 16;  // a multiple of kPacket
constexpr int kTileHeight = 8;
constexpr int kMaxAoSamples = 8;  // SkyLight::aoSamples is clamped to 1..8
constexpr int kMaxGlassCrossings = 6;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Salts that keep the random dimensions of one sample independent.
enum Salt : uint32_t { kLensSalt = 0x1u, kSunSalt = 0x2u, kAoSalt = 0x100u };

// Embree reports errors through a callback that may run on any worker thread.
struct EmbreeErrors {
  std::mutex mutex;
  std::string last;
};

void embreeErrorHandler(void* userPtr, RTCError code, const char* message) {
  auto* errors = static_cast<EmbreeErrors*>(userPtr);
  const std::lock_guard lock(errors->mutex);
  errors->last = "embree error " + std::to_string(int(code)) + ": " + (message ? message : "");
}

// What a camera ray found, in one lane of a packet.
struct SurfaceHit {
  enum Kind : uint8_t { None, Mesh, Ground } kind = None;
  Eigen::Vector3f position = Eigen::Vector3f::Zero();         // world, m
  Eigen::Vector3f geometricNormal = Eigen::Vector3f::UnitZ();  // unit, facing the ray origin
  Eigen::Vector3f shadingNormal = Eigen::Vector3f::UnitZ();    // unit, same hemisphere as geometricNormal
  Eigen::Vector3f albedo = Eigen::Vector3f::Zero();
  uint16_t material = 0;
};

// Everything one frame's tracing needs, read-only and shared by all tiles.
struct FrameContext {
  const RenderGeometry& geometry;
  const RenderSettings& settings;
  const Camera& camera;
  const ResolvedLighting& lighting;
  const std::vector<uint32_t> (&triangleOf)[2];
  bool hasGlass;
  RTCScene scene;
};

float groundDistance(const FrameContext& f, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir) {
  if (!f.lighting.groundEnabled || dir.z() == 0.0f) return kInfinity;
  const float t = (f.lighting.groundHeight - origin.z()) / dir.z();
  return t > 0.0f ? t : kInfinity;
}

SurfaceHit resolveHit(const FrameContext& f, const RTCRayHit8& rh, int lane) {
  SurfaceHit hit;
  const Eigen::Vector3f origin(rh.ray.org_x[lane], rh.ray.org_y[lane], rh.ray.org_z[lane]);
  const Eigen::Vector3f dir(rh.ray.dir_x[lane], rh.ray.dir_y[lane], rh.ray.dir_z[lane]);
  const bool meshHit = rh.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
  const float tMesh = meshHit ? rh.ray.tfar[lane] : kInfinity;
  const float tGround = groundDistance(f, origin, dir);
  if (tMesh == kInfinity && tGround == kInfinity) return hit;

  if (tMesh <= tGround) {
    const uint32_t prim = f.triangleOf[rh.hit.geomID[lane]][rh.hit.primID[lane]];
    const auto& tri = f.geometry.triangles[prim];
    const Eigen::Vector3f& a = f.geometry.vertices[tri[0]];
    Eigen::Vector3f ng = (f.geometry.vertices[tri[1]] - a).cross(f.geometry.vertices[tri[2]] - a).normalized();
    const float u = rh.hit.u[lane], v = rh.hit.v[lane];
    const Eigen::Vector3f* n = &f.geometry.cornerNormals[3 * size_t(prim)];
    Eigen::Vector3f ns = ((1.0f - u - v) * n[0] + u * n[1] + v * n[2]).normalized();
    if (ng.dot(dir) > 0.0f) {  // seen from behind (inside a broken shell): shade the side we see
      ng = -ng;
      ns = -ns;
    }
    // An interpolated normal pointing away from the eye shades black; fall back to the face.
    if (!(ns.dot(dir) < 0.0f)) ns = ng;
    hit.kind = SurfaceHit::Mesh;
    hit.position = origin + tMesh * dir;
    hit.geometricNormal = ng;
    hit.shadingNormal = ns;
    hit.material = f.geometry.materialSlot[prim];
    // Ground-tagged meshes (a table top, a ramp) get the floor's checker so motion reads on them too.
    hit.albedo = hit.material == uint16_t(SurfaceTag::Ground)
                     ? groundAlbedo(f.lighting, f.geometry.materials[hit.material], hit.position)
                     : f.geometry.materials[hit.material].baseColor;
  } else {
    hit.kind = SurfaceHit::Ground;
    hit.position = origin + tGround * dir;
    hit.position.z() = f.lighting.groundHeight;
    const float side = origin.z() >= f.lighting.groundHeight ? 1.0f : -1.0f;
    hit.geometricNormal = hit.shadingNormal = Eigen::Vector3f(0, 0, side);
    hit.material = uint16_t(SurfaceTag::Ground);
    hit.albedo = groundAlbedo(f.lighting, f.geometry.materials[hit.material], hit.position);
  }
  return hit;
}

// Fills an occlusion packet and returns, per lane, 1 if the ray reaches tfar unblocked.
// Rays with direction below the surface or invalid lanes report 0.
void traceVisibility(const FrameContext& f, const SurfaceHit (&hits)[kPacket],
                     const Eigen::Vector3f (&dirs)[kPacket], float maxDistance, bool blockedByGround,
                     float (&visible)[kPacket]) {
  alignas(64) int valid[kPacket];
  alignas(64) RTCRay8 ray;
  for (int lane = 0; lane < kPacket; ++lane) {
    visible[lane] = 0.0f;
    valid[lane] = 0;
    ray.tfar[lane] = 0.0f;
    if (hits[lane].kind == SurfaceHit::None || hits[lane].geometricNormal.dot(dirs[lane]) <= 0.0f) continue;
    // Offset along the geometric normal (not along the ray) so grazing rays do not
    // re-hit their own triangle: no shadow acne.
    const Eigen::Vector3f o = hits[lane].position + rayOffset(f.lighting, hits[lane].position) * hits[lane].geometricNormal;
    // The ground blocks the sun, but not sky light: an unshadowed floor is bright, and
    // counting it as an occluder would darken every wall twice (skyShape in
    // shadeSurface already dims downward faces).
    if (blockedByGround && groundDistance(f, o, dirs[lane]) < maxDistance) continue;
    valid[lane] = -1;
    ray.org_x[lane] = o.x();
    ray.org_y[lane] = o.y();
    ray.org_z[lane] = o.z();
    ray.dir_x[lane] = dirs[lane].x();
    ray.dir_y[lane] = dirs[lane].y();
    ray.dir_z[lane] = dirs[lane].z();
    ray.tnear[lane] = 0.0f;
    ray.tfar[lane] = maxDistance;
    ray.time[lane] = 0.0f;
    ray.mask[lane] = 0xFFFFFFFFu;
    ray.id[lane] = 0;
    ray.flags[lane] = 0;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  rtcOccluded8(valid, f.scene, &context, &ray);
  for (int lane = 0; lane < kPacket; ++lane)
    if (valid[lane] && ray.tfar[lane] >= 0.0f) visible[lane] = 1.0f;  // Embree sets -inf when blocked
}

// Lanes whose camera ray hit glass collect its reflection, lose its transmittance
// and continue straight on (see glassInterface) until they reach something opaque,
// the floor or the sky. A bowl is 4 crossings; rays still in glass after
// kMaxGlassCrossings see the sky.
void traceThroughGlass(const FrameContext& f, const int (&primaryValid)[kPacket], RTCRayHit8& rh,
                       SurfaceHit (&hits)[kPacket], Eigen::Vector3f (&throughput)[kPacket],
                       Eigen::Vector3f (&glassLight)[kPacket]) {
  for (int crossing = 0; crossing < kMaxGlassCrossings; ++crossing) {
    alignas(64) int valid[kPacket];
    bool any = false;
    for (int lane = 0; lane < kPacket; ++lane) {
      valid[lane] = 0;
      SurfaceHit& h = hits[lane];
      if (!primaryValid[lane] || h.kind != SurfaceHit::Mesh || !f.geometry.materials[h.material].glassLike) continue;
      const Eigen::Vector3f dir(rh.ray.dir_x[lane], rh.ray.dir_y[lane], rh.ray.dir_z[lane]);
      Eigen::Vector3f transmittance;
      glassLight[lane] += throughput[lane].cwiseProduct(
          glassInterface(f.lighting, f.geometry.materials[h.material], h.shadingNormal, -dir, transmittance));
      throughput[lane] = throughput[lane].cwiseProduct(transmittance);
      // Start just behind the surface (the geometric normal faces the eye).
      const Eigen::Vector3f o = h.position - rayOffset(f.lighting, h.position) * h.geometricNormal;
      rh.ray.org_x[lane] = o.x();
      rh.ray.org_y[lane] = o.y();
      rh.ray.org_z[lane] = o.z();
      rh.ray.tnear[lane] = 0.0f;
      rh.ray.tfar[lane] = kInfinity;
      rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
      h = SurfaceHit{};
      valid[lane] = -1;
      any = true;
    }
    if (!any) return;
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect8(valid, f.scene, &context, &rh);
    for (int lane = 0; lane < kPacket; ++lane)
      if (valid[lane]) hits[lane] = resolveHit(f, rh, lane);
  }
  for (int lane = 0; lane < kPacket; ++lane)  // still inside glass: let the sky show
    if (hits[lane].kind == SurfaceHit::Mesh && f.geometry.materials[hits[lane].material].glassLike)
      hits[lane] = SurfaceHit{};
}

// One packet: kPacket pixels of row y starting at x0, all samples; adds linear radiance.
void renderPacket(const FrameContext& f, int x0, int y, float* out, size_t& nonFiniteSamples) {
  const RenderSettings& s = f.settings;
  const auto spp = uint32_t(std::max(1, s.samplesPerPixel));
  const int aoSamples = f.lighting.ambientOcclusion ? std::clamp(s.sky.aoSamples, 1, kMaxAoSamples) : 0;
  Eigen::Vector3f sum[kPacket];
  StratifiedSequence lens[kPacket], sun[kPacket], ao[kMaxAoSamples][kPacket];
  for (int lane = 0; lane < kPacket; ++lane) {
    sum[lane].setZero();
    const uint32_t pixelId = uint32_t(y) * uint32_t(s.width) + uint32_t(x0 + lane);
    lens[lane] = StratifiedSequence(pixelId, spp, kLensSalt);
    sun[lane] = StratifiedSequence(pixelId, spp, kSunSalt);
    for (int a = 0; a < aoSamples; ++a) ao[a][lane] = StratifiedSequence(pixelId, spp, kAoSalt + uint32_t(a));
  }

  for (uint32_t sample = 0; sample < spp; ++sample) {
    alignas(64) int valid[kPacket];
    alignas(64) RTCRayHit8 rh;
    for (int lane = 0; lane < kPacket; ++lane) {
      valid[lane] = x0 + lane < s.width ? -1 : 0;
      const Eigen::Vector2f jitter = lens[lane](sample);
      const Ray r = f.camera.generateRay(float(x0 + lane) + jitter.x(), float(y) + jitter.y());
      rh.ray.org_x[lane] = r.origin.x();
      rh.ray.org_y[lane] = r.origin.y();
      rh.ray.org_z[lane] = r.origin.z();
      rh.ray.dir_x[lane] = r.direction.x();
      rh.ray.dir_y[lane] = r.direction.y();
      rh.ray.dir_z[lane] = r.direction.z();
      rh.ray.tnear[lane] = 0.0f;
      rh.ray.tfar[lane] = kInfinity;
      rh.ray.time[lane] = 0.0f;
      rh.ray.mask[lane] = 0xFFFFFFFFu;
      rh.ray.id[lane] = uint32_t(lane);
      rh.ray.flags[lane] = 0;
      rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    rtcIntersect8(valid, f.scene, &context, &rh);

    SurfaceHit hits[kPacket];
    Eigen::Vector3f throughput[kPacket], glassLight[kPacket];
    for (int lane = 0; lane < kPacket; ++lane) {
      if (valid[lane]) hits[lane] = resolveHit(f, rh, lane);
      throughput[lane].setOnes();
      glassLight[lane].setZero();
    }
    if (f.hasGlass) traceThroughGlass(f, valid, rh, hits, throughput, glassLight);

    Eigen::Vector3f dirs[kPacket];
    for (int lane = 0; lane < kPacket; ++lane) {
      dirs[lane] = uniformCone(f.lighting.sunDirection, f.lighting.sunCosRadius,
                               sun[lane](sample));
    }
    float sunVisible[kPacket];
    traceVisibility(f, hits, dirs, kInfinity, true, sunVisible);

    float skyVisible[kPacket];
    for (int lane = 0; lane < kPacket; ++lane) skyVisible[lane] = 1.0f;
    if (aoSamples > 0) {
      for (int lane = 0; lane < kPacket; ++lane) skyVisible[lane] = 0.0f;
      for (int a = 0; a < aoSamples; ++a) {
        for (int lane = 0; lane < kPacket; ++lane)
          dirs[lane] = cosineHemisphere(hits[lane].kind == SurfaceHit::None ? Eigen::Vector3f::UnitZ()
                                                                             : hits[lane].geometricNormal,
                                        ao[a][lane](sample));
        float open[kPacket];
        traceVisibility(f, hits, dirs, f.lighting.aoDistance, false, open);
        for (int lane = 0; lane < kPacket; ++lane) skyVisible[lane] += open[lane] / float(aoSamples);
      }
    }

    for (int lane = 0; lane < kPacket; ++lane) {
      if (!valid[lane]) continue;
      const Eigen::Vector3f dir(rh.ray.dir_x[lane], rh.ray.dir_y[lane], rh.ray.dir_z[lane]);
      Eigen::Vector3f radiance;
      if (hits[lane].kind == SurfaceHit::None) {
        radiance = backgroundRadiance(f.lighting, dir);
      } else {
        const SurfaceHit& h = hits[lane];
        radiance = shadeSurface(f.lighting, f.geometry.materials[h.material], h.albedo, h.shadingNormal, -dir,
                                sunVisible[lane], skyVisible[lane]);
        if (h.kind == SurfaceHit::Ground) {
          const float fade = floorFade(f.lighting, h.position);
          radiance = (1.0f - fade) * radiance + fade * backgroundRadiance(f.lighting, Eigen::Vector3f::UnitX());
        }
      }
      radiance = glassLight[lane] + throughput[lane].cwiseProduct(radiance);
      if (!radiance.allFinite()) {
        ++nonFiniteSamples;
        continue;
      }
      sum[lane] += radiance;
    }
  }

  for (int lane = 0; lane < kPacket && x0 + lane < s.width; ++lane) {
    const Eigen::Vector3f pixel = sum[lane] * (s.exposure / float(spp));
    for (int c = 0; c < 3; ++c) out[3 * lane + c] = s.highlightRolloff ? highlightRolloff(pixel[c]) : pixel[c];
  }
}

class EmbreeRenderer final : public Renderer {
 public:
  EmbreeRenderer() {
    device_ = rtcNewDevice(nullptr);
    if (!device_)
      throw std::runtime_error("render: embree device failed to start (error " +
                               std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(device_, embreeErrorHandler, &errors_);
  }
  ~EmbreeRenderer() override { rtcReleaseDevice(device_); }

  Backend backend() const override { return Backend::Embree; }

  Image render(std::span<const SurfaceMesh> meshes, const RenderSettings& settings) override {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    stats_ = {};
    const auto [geometry, camera, lighting] = prepareFrame(meshes, settings);
    std::vector<uint32_t> triangleOf[2];
    for (size_t t = 0; t < geometry.triangles.size(); ++t)
      triangleOf[geometry.materials[geometry.materialSlot[t]].glassLike ? kGlassGeometry : kOpaqueGeometry]
          .push_back(uint32_t(t));
    errors_.last.clear();
    EmbreeScene scene(device_, geometry, triangleOf);
    if (!errors_.last.empty()) throw std::runtime_error("render: " + errors_.last);
    const auto built = Clock::now();

    Image image(settings.width, settings.height);
    const FrameContext frame{geometry, settings, camera, lighting, triangleOf, !triangleOf[kGlassGeometry].empty(),
                             scene.get()};
    const int tilesX = (settings.width + kTileWidth - 1) / kTileWidth;
    const int tilesY = (settings.height + kTileHeight - 1) / kTileHeight;
    tbb::combinable<size_t> nonFinite([] { return size_t(0); });
    tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& range) {
      size_t& bad = nonFinite.local();
      for (int tile = range.begin(); tile != range.end(); ++tile) {
        const int tx = (tile % tilesX) * kTileWidth, ty = (tile / tilesX) * kTileHeight;
        for (int y = ty; y < std::min(ty + kTileHeight, settings.height); ++y)
          for (int x = tx; x < std::min(tx + kTileWidth, settings.width); x += kPacket) {
            // Lanes past the right edge are traced into a scratch buffer and dropped.
            float scratch[3 * kPacket];
            renderPacket(frame, x, y, scratch, bad);
            const int n = std::min(kPacket, settings.width - x);
            std::copy(scratch, scratch + 3 * n, image.pixel(x, y));
          }
      }
    });
    if (!errors_.last.empty()) throw std::runtime_error("render: " + errors_.last);

    const auto done = Clock::now();
    const size_t spp = size_t(std::max(1, settings.samplesPerPixel));
    const size_t pixels = size_t(settings.width) * size_t(settings.height);
    stats_.trianglesDrawn = geometry.triangles.size();
    stats_.nonFiniteTriangles = geometry.nonFiniteTriangles;
    stats_.degenerateTriangles = geometry.degenerateTriangles;
    stats_.nonFiniteSamples = nonFinite.combine(std::plus<>());
    stats_.primaryRays = pixels * spp;
    stats_.secondaryRays =
        pixels * spp * (1 + (settings.sky.ambientOcclusion ? size_t(std::clamp(settings.sky.aoSamples, 1, kMaxAoSamples)) : 0));
    stats_.sceneBuildSeconds = std::chrono::duration<double>(built - start).count();
    stats_.drawSeconds = std::chrono::duration<double>(done - built).count();
    return image;
  }

 private:
  RTCDevice device_ = nullptr;
  EmbreeErrors errors_;  // written by Embree's error callback
};

}  // namespace

std::unique_ptr<Renderer> makeEmbreeRenderer() { return std::make_unique<EmbreeRenderer>(); }

}  // namespace fracture::render
