#include "app/scene/toughness_field_loader.hpp"

#include <string>

namespace fracture::app {

std::shared_ptr<const sim::ToughnessField> readToughnessField(MapReader& material) {
  if (!material.has("toughness_field")) {
    material.allow("toughness_field");
    return nullptr;
  }
  MapReader r = material.map("toughness_field");
  sim::ToughnessFieldSettings s;
  s.spread = r.nonNegative("spread", 0);
  if (s.spread > 10) r.fail("spread", "must be at most 10 (a coefficient of variation), got " + std::to_string(s.spread));
  if (s.spread > 0) {
    s.correlationLength = r.positive("correlation_length");
    s.seed = static_cast<std::uint64_t>(r.integer("seed", 1, 0, 2147483647));
  } else {
    if (r.has("correlation_length") || r.has("seed"))
      r.fail(r.has("seed") ? "seed" : "correlation_length", "is for a random field: give spread > 0 too");
  }
  if (r.has("weak_planes")) {
    const auto items = r.sequence("weak_planes");
    for (std::size_t i = 0; i < items.size(); ++i) {
      MapReader p(r.file(), items[i], r.keyPath("weak_planes") + "[" + std::to_string(i) + "]");
      sim::WeakPlane w;
      w.point = p.vec3("point");
      const sim::Vec3 n = p.vec3("normal");
      if (!(n.norm() > 0)) p.fail("normal", "must not be the zero vector");
      w.normal = n.normalized();
      w.width = p.positive("width");
      w.factor = p.positive("factor");
      p.finish();
      s.weakPlanes.push_back(w);
    }
  } else {
    r.allow("weak_planes");
  }
  if (!(s.spread > 0) && s.weakPlanes.empty())
    r.fail("spread", "a toughness field needs spread (a random field) or weak_planes");
  r.finish();
  return std::make_shared<const sim::ToughnessField>(std::move(s));
}

}  // namespace fracture::app
