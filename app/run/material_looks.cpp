#include "app/run/material_looks.hpp"

#include <array>

namespace fracture::app {

namespace {
std::size_t lookCount(const BodyMaterialNames& names, std::size_t b) {
  return b < names.size() && !names[b].empty() ? names[b].size() : 1;
}
}  // namespace

BodyMaterialNames materialNames(const sim::World& world) {
  BodyMaterialNames names;
  for (const sim::Body& b : world.bodies) {
    names.emplace_back();
    const sim::Materials m = b.materials();
    for (std::size_t k = 0; k < m.size(); ++k) names.back().push_back(m[k].name);
  }
  return names;
}

int materialSlot(const BodyMaterialNames& names, std::size_t b, std::size_t k) {
  std::size_t slot = 0;
  for (std::size_t j = 0; j < b; ++j) slot += lookCount(names, j);
  return static_cast<int>(slot + k);
}

render::Material paletteLook(std::size_t k, const render::Material& outer) {
  // Linear RGB, dark enough to read against the grey outer look and the warm crack faces:
  // brick red, slate blue, moss, ochre.
  static constexpr std::array<std::array<float, 3>, 4> kPalette = {
      {{0.42f, 0.14f, 0.08f}, {0.16f, 0.24f, 0.40f}, {0.24f, 0.32f, 0.12f}, {0.50f, 0.34f, 0.08f}}};
  const auto& c = kPalette[(k - 1) % kPalette.size()];
  render::Material m = outer;
  m.baseColor = Eigen::Vector3f(c[0], c[1], c[2]);
  return m;
}

std::vector<render::Material> materialLooks(const RenderSpec& spec, const std::vector<std::string>& bodies,
                                            const BodyMaterialNames& names, const render::Material& outer) {
  std::vector<render::Material> looks;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const auto body = spec.bodyMaterials.find(bodies[b]);
    const render::Material own = body != spec.bodyMaterials.end() ? body->second : outer;
    for (std::size_t k = 0; k < lookCount(names, b); ++k) {
      const bool named = b < names.size() && !names[b].empty();
      const auto byName = named ? spec.materialLooks.find(names[b][k]) : spec.materialLooks.end();
      if (byName != spec.materialLooks.end())
        looks.push_back(byName->second);
      else
        looks.push_back(k == 0 ? own : paletteLook(k, outer));
    }
  }
  return looks;
}

}  // namespace fracture::app
