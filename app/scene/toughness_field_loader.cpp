#include "app/scene/toughness_field_loader.hpp"

#include <filesystem>
#include <string>

#include "app/scene/vertex_property_ply.hpp"
#include "app/scene/scalar_number.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

// boxes: [{min, max, factor}, ...]
std::vector<sim::FactorBox> readBoxes(MapReader& r) {
  std::vector<sim::FactorBox> boxes;
  if (!r.has("boxes")) {
    r.allow("boxes");
    return boxes;
  }
  const auto items = r.sequence("boxes");
  if (items.empty()) r.fail("boxes", "must list at least one box {min, max, factor}");
  for (std::size_t i = 0; i < items.size(); ++i) {
    MapReader b(r.file(), items[i], r.keyPath("boxes") + "[" + std::to_string(i) + "]");
    sim::FactorBox box;
    box.min = b.vec3("min");
    box.max = b.vec3("max");
    if (!(box.min.array() < box.max.array()).all()) b.fail("max", "must exceed min in x, y and z");
    box.factor = b.positive("factor");
    b.finish();
    boxes.push_back(box);
  }
  return boxes;
}

// polylines: [{points: [[x, y, z], ...], width, factor}, ...]: bands around bent lines.
std::vector<sim::WeakPolyline> readPolylines(MapReader& r) {
  std::vector<sim::WeakPolyline> lines;
  if (!r.has("polylines")) {
    r.allow("polylines");
    return lines;
  }
  const auto items = r.sequence("polylines");
  if (items.empty()) r.fail("polylines", "must list at least one polyline {points, width, factor}");
  for (std::size_t i = 0; i < items.size(); ++i) {
    MapReader m(r.file(), items[i], r.keyPath("polylines") + "[" + std::to_string(i) + "]");
    sim::WeakPolyline line;
    line.points = m.vec3List("points");
    if (line.points.size() < 2)
      m.fail("points", "must list at least 2 points [x, y, z] (the ends of a segment), got " +
                           std::to_string(line.points.size()));
    for (std::size_t k = 1; k < line.points.size(); ++k)
      if (!((line.points[k] - line.points[k - 1]).squaredNorm() > 0))
        failAt(m.file(), m.node()["points"][k],
               m.keyPath("points") + "[" + std::to_string(k) + "] repeats points[" + std::to_string(k - 1) +
                   "]: a segment must have a length > 0");
    line.width = m.positive("width");
    line.factor = m.positive("factor");
    m.finish();
    lines.push_back(std::move(line));
  }
  return lines;
}

// surface_factor: {path, property, scale}: an ASCII PLY with a factor per vertex.
sim::SurfaceFactor readSurfaceFactor(MapReader& r) {
  if (!r.has("surface_factor")) {
    r.allow("surface_factor");
    return {};
  }
  MapReader m = r.map("surface_factor");
  namespace fs = std::filesystem;
  const std::string rel = m.string("path");
  const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(m.file()).parent_path() / rel;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) m.fail("path", "names no file: " + p.string() + " (an ASCII PLY, relative to the scene)");
  const std::string property = m.string("property");
  const double scale = m.positive("scale", 1.0);
  m.finish();
  // The PLY's errors name its file and line, and then the scene's key that read it.
  const std::string context = " (for " + r.keyPath("surface_factor") + ", " + m.where() + ")";
  PropertySurface ply;
  try {
    ply = readVertexPropertyPly(p.string(), property, scale);
  } catch (const Error& e) {
    throw inputError(e.what() + context);
  }
  for (std::size_t v = 0; v < ply.values.size(); ++v)
    if (!(ply.values[v] > 0))
      throw inputError(p.string() + ":" + std::to_string(ply.valueLine[v]) + ": vertex " + std::to_string(v) +
                       "'s property '" + property + "' must be > 0 (a factor on the toughness), got " +
                       shortNumber(ply.values[v]) + context);
  return {std::move(ply.surface.vertices), std::move(ply.surface.triangles), std::move(ply.values)};
}

}  // namespace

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
  s.weakPolylines = readPolylines(r);
  s.boxes = readBoxes(r);
  s.surface = readSurfaceFactor(r);
  if (!(s.spread > 0) && s.weakPlanes.empty() && s.weakPolylines.empty() && s.boxes.empty() &&
      s.surface.triangles.empty())
    r.fail("spread",
           "a toughness field needs spread (a random field), weak_planes, polylines, boxes or surface_factor");
  r.finish();
  return std::make_shared<const sim::ToughnessField>(std::move(s));
}

}  // namespace fracture::app
