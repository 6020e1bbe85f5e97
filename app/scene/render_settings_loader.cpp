#include "app/scene/render_settings_loader.hpp"

#include "app/scene/scalar_number.hpp"
#include "app/scene/yaml_reader.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

Eigen::Vector3f vec3f(MapReader& r, const std::string& key, const Eigen::Vector3f& fallback) {
  return r.vec3(key, fallback.cast<double>()).cast<float>();
}

Eigen::Vector3f colour(MapReader& r, const std::string& key, const Eigen::Vector3f& fallback) {
  const Eigen::Vector3f c = vec3f(r, key, fallback);
  if ((c.array() < 0).any()) r.fail(key, "must be a linear RGB colour with components >= 0");
  return c;
}

render::Material readMaterial(MapReader r, render::Material m) {
  m.baseColor = colour(r, "color", m.baseColor);
  m.roughness = static_cast<float>(r.nonNegative("roughness", m.roughness));
  if (m.roughness > 1) r.fail("roughness", "must be in [0, 1]");
  m.specular = static_cast<float>(r.nonNegative("specular", m.specular));
  m.glassLike = r.boolean("glass", m.glassLike);
  r.finish();
  return m;
}

void readResolution(MapReader& r, render::RenderSettings& s) {
  if (r.has("resolution")) {
    const auto v = r.sequence("resolution");
    if (v.size() != 2) r.fail("resolution", "must be [width, height]");
    double w = 0, h = 0;
    if (!v[0].IsScalar() || !parseScalarNumber(v[0].Scalar(), w, false) || !v[1].IsScalar() ||
        !parseScalarNumber(v[1].Scalar(), h, false) || w < 16 || h < 16 || w > 8192 || h > 8192 || w != int(w) ||
        h != int(h))
      r.fail("resolution", "must be two whole numbers of pixels from 16 to 8192");
    s.width = int(w);
    s.height = int(h);
  }
}

void readCamera(MapReader& r, RenderSpec& spec) {
  render::RenderSettings& s = spec.settings;
  if (r.has("camera") && !(r.node()["camera"].IsScalar() && r.node()["camera"].Scalar() == "auto")) {
    MapReader c = r.map("camera");
    spec.cameraAuto = false;
    s.camera.mode = render::CameraSettings::Mode::Manual;
    s.camera.position = vec3f(c, "position", s.camera.position);
    s.camera.lookAt = vec3f(c, "look_at", s.camera.lookAt);
    s.camera.up = vec3f(c, "up", s.camera.up);
    s.camera.verticalFovDegrees = static_cast<float>(c.positive("fov_deg", s.camera.verticalFovDegrees));
    if (s.camera.verticalFovDegrees >= 170) c.fail("fov_deg", "must be below 170 degrees");
    if ((s.camera.position - s.camera.lookAt).norm() == 0) c.fail("look_at", "must differ from position");
    c.finish();
  } else {
    r.allow("camera");
  }
}

// The sun, the sky and the ground plane's look.
void readLights(MapReader& r, render::RenderSettings& s) {
  if (r.has("sun")) {
    MapReader l = r.map("sun");
    s.sun.direction = vec3f(l, "direction", s.sun.direction);
    if (s.sun.direction.norm() == 0) l.fail("direction", "must not be the zero vector");
    s.sun.color = colour(l, "color", s.sun.color);
    s.sun.intensity = static_cast<float>(l.nonNegative("intensity", s.sun.intensity));
    s.sun.angularRadiusDegrees = static_cast<float>(l.nonNegative("angular_radius_deg", s.sun.angularRadiusDegrees));
    l.finish();
  }
  if (r.has("sky")) {
    MapReader l = r.map("sky");
    s.sky.color = colour(l, "color", s.sky.color);
    s.sky.intensity = static_cast<float>(l.nonNegative("intensity", s.sky.intensity));
    s.sky.ambientOcclusion = l.boolean("ambient_occlusion", s.sky.ambientOcclusion);
    s.sky.aoDistance = static_cast<float>(l.nonNegative("ao_distance", s.sky.aoDistance));
    s.sky.aoSamples = l.integer("ao_samples", s.sky.aoSamples, 1, 8);
    l.finish();
  }
  if (r.has("ground")) {
    MapReader g = r.map("ground");
    s.ground.enabled = g.boolean("visible", s.ground.enabled);
    s.ground.checkerSize = static_cast<float>(g.nonNegative("checker_size", s.ground.checkerSize));
    g.finish();
  }
}

// Materials per surface tag, per body by name, and per scene material by name.
void readMaterials(MapReader& r, RenderSpec& spec) {
  render::RenderSettings& s = spec.settings;
  if (r.has("materials")) {
    MapReader m = r.map("materials");
    const char* tags[] = {"outer", "fracture", "obstacle", "ground"};
    for (int t = 0; t < render::kSurfaceTagCount; ++t)
      if (m.has(tags[t])) s.tagMaterials[t] = readMaterial(m.map(tags[t]), s.tagMaterials[t]);
      else m.allow(tags[t]);
    m.finish();
  }
  if (r.has("bodies")) {
    MapReader b = r.map("bodies");
    for (auto it = b.node().begin(); it != b.node().end(); ++it) {
      const std::string name = it->first.Scalar();
      spec.bodyMaterials[name] = readMaterial(b.map(name), s.tagMaterials[0]);
    }
    b.finish();
  }
  if (r.has("by_material")) {
    MapReader b = r.map("by_material");
    for (auto it = b.node().begin(); it != b.node().end(); ++it) {
      const std::string name = it->first.Scalar();
      spec.materialLooks[name] = readMaterial(b.map(name), s.tagMaterials[0]);
    }
    b.finish();
  }
}

}  // namespace

RenderSpec loadRenderSpec(const std::string& file, const YAML::Node* node) {
  RenderSpec spec;
  render::RenderSettings& s = spec.settings;
  // Defaults for animation frames: 960x540 at 8 samples renders in well under a second.
  s.width = 960;
  s.height = 540;
  s.samplesPerPixel = 8;
  if (!node) return spec;
  spec.section = YAML::Dump(*node);
  MapReader r(file, *node, "render");
  const std::string backend = r.string("backend", "embree");
  if (backend == "embree")
    s.backend = render::Backend::Embree;
  else if (backend == "osmesa")
    s.backend = render::Backend::OSMesa;
  else
    r.fail("backend", "must be embree or osmesa, got '" + backend + "'");
  readResolution(r, s);
  s.samplesPerPixel = r.integer("spp", s.samplesPerPixel, 1, 1024);
  s.exposure = static_cast<float>(r.positive("exposure", s.exposure));
  readCamera(r, spec);
  readLights(r, s);
  readMaterials(r, spec);
  r.finish();
  return spec;
}

}  // namespace fracture::app
