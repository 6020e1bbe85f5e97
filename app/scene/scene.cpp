#include "app/scene/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "app/scene/obstacle_loader.hpp"
#include "app/scene/probe_loader.hpp"
#include "app/scene/render_settings_loader.hpp"
#include "app/scene/scalar_number.hpp"
#include "app/scene/material_regions.hpp"
#include "app/scene/toughness_field_loader.hpp"
#include "app/scene/yaml_reader.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

namespace {

Eigen::Quaterniond readOrientation(MapReader& parent, const std::string& key) {
  if (!parent.has(key)) {
    parent.allow(key);
    return Eigen::Quaterniond::Identity();
  }
  MapReader r = parent.map(key);
  const Vec3 axis = r.vec3("axis");
  if (axis.norm() == 0) r.fail("axis", "must not be the zero vector");
  const bool deg = r.has("angle_deg");
  const double angle = deg ? r.number("angle_deg") * M_PI / 180 : r.number("angle", 0.0);
  r.allow("angle_deg");
  r.finish();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

Placement readPlacement(MapReader& r) {
  Placement p;
  p.position = r.vec3("position", Vec3::Zero());
  p.orientation = readOrientation(r, "orientation");
  return p;
}

// YAML aliases let a few lines name a CSG tree of 2^40 shapes, or one that contains
// itself (`&s {shapes: [*s, *s]}`); these bounds stop both long before memory or the
// stack runs out, and lie far beyond any tree gmsh could mesh in useful time.
constexpr int kMaxShapeDepth = 32;
constexpr std::size_t kMaxShapes = 10000;  // in the whole scene
constexpr double kMinMeshSize = 1e-9;       // m

// A shape read from a surface or tetrahedral mesh file, relative to the scene file.
void readMeshFile(MapReader& r, const std::string& file, Shape& s) {
  const std::string rel = r.string("path");
  s.scale = r.positive("scale", 1.0);
  fs::path p = fs::path(file).parent_path() / rel;
  if (fs::path(rel).is_absolute()) p = rel;
  const std::string ext = p.extension().string();
  if (ext == ".stl" || ext == ".STL" || ext == ".obj" || ext == ".OBJ")
    s.type = Shape::Type::SurfaceFile;
  else if (ext == ".msh" || ext == ".node" || ext == ".ele")
    s.type = Shape::Type::TetFile;
  else
    r.fail("path", "must name a .stl or .obj surface or a .msh or .node/.ele tetrahedral mesh, got '" + rel + "'");
  std::error_code ec;
  if (s.type == Shape::Type::TetFile && ext != ".msh") p.replace_extension(".node");
  if (!fs::is_regular_file(p, ec)) r.fail("path", "names a file that does not exist: " + p.string());
  s.path = p.string();
}

Shape readShape(const std::string& file, const YAML::Node& node, const std::string& path, int depth,
                std::size_t& shapes, const Scene& scene) {
  if (depth > kMaxShapeDepth)
    failAt(file, node, path + ": shapes nest deeper than " + std::to_string(kMaxShapeDepth) +
                           " levels (does a YAML alias refer to the shape that contains it?)");
  if (++shapes > kMaxShapes)
    failAt(file, node, path + ": the scene has more than " + std::to_string(kMaxShapes) +
                           " shapes (YAML aliases can multiply them)");
  MapReader r(file, node, path);
  Shape s;
  s.where = r.where();
  const std::string type = r.string("type");
  if (type == "box") {
    s.type = Shape::Type::Box;
    s.size = r.vec3("size");
    if ((s.size.array() <= 0).any()) r.fail("size", "must have three positive edge lengths");
  } else if (type == "sphere") {
    s.type = Shape::Type::Sphere;
    s.radius = r.positive("radius");
  } else if (type == "cylinder") {
    s.type = Shape::Type::Cylinder;
    s.radius = r.positive("radius");
    s.height = r.positive("height");
  } else if (type == "bowl") {
    s.type = Shape::Type::Bowl;
    s.radius = r.positive("radius");
    s.thickness = r.positive("thickness");
    if (s.thickness >= s.radius) r.fail("thickness", "must be less than the radius " + shortNumber(s.radius));
  } else if (type == "union" || type == "difference" || type == "intersection") {
    s.type = type == "union" ? Shape::Type::Union : type == "difference" ? Shape::Type::Difference
                                                                         : Shape::Type::Intersection;
    const auto items = r.sequence("shapes");
    if (items.size() < 2) r.fail("shapes", "must list at least two shapes, got " + std::to_string(items.size()));
    for (std::size_t i = 0; i < items.size(); ++i)
      s.children.push_back(
          readShape(file, items[i], r.keyPath("shapes") + "[" + std::to_string(i) + "]", depth + 1, shapes, scene));
  } else if (type == "mesh") {
    readMeshFile(r, file, s);
  } else {
    r.fail("type", "must be one of box, sphere, cylinder, bowl, union, difference, intersection, mesh; got '" +
                       type + "'");
  }
  s.placement = readPlacement(r);
  if (r.has("material")) {
    if (depth == 0) r.fail("material", "belongs on the body or the region, not on its shape");
    s.material = r.string("material");
    if (!scene.materials.count(s.material))
      r.fail("material", "names no material under materials: '" + s.material + "'");
    if (!containmentDefined(s))
      r.fail("material", "is supported on box, sphere and cylinder operands and on CSG operands made of them");
  }
  r.finish();
  return s;
}

// `regions:` of a body: each {shape: {type: box|sphere|cylinder|mesh, ...}, material: NAME};
// a mesh region is a surface file (.stl, .obj), read and checked closed at build time.
std::vector<MaterialRegion> readRegions(MapReader& body, const Scene& scene, std::size_t& shapes) {
  std::vector<MaterialRegion> out;
  const auto items = body.sequence("regions");
  for (std::size_t k = 0; k < items.size(); ++k) {
    MapReader rr(body.file(), items[k], body.keyPath("regions") + "[" + std::to_string(k) + "]");
    MaterialRegion region;
    region.where = rr.where();
    region.key = body.keyPath("regions") + "[" + std::to_string(k) + "]";
    if (!rr.has("shape")) rr.fail("shape", "is required: a region is a shape {type: box|sphere|cylinder|mesh, ...}");
    region.shape = readShape(body.file(), rr.get("shape"), rr.keyPath("shape"), 0, shapes, scene);
    const Shape::Type t = region.shape.type;
    if (t == Shape::Type::TetFile)
      rr.fail("shape", "is a tetrahedral mesh file; a mesh region must be a closed triangle surface (.stl or .obj)");
    if (t != Shape::Type::Box && t != Shape::Type::Sphere && t != Shape::Type::Cylinder &&
        t != Shape::Type::SurfaceFile)
      rr.fail("shape", "must be a box, sphere, cylinder or mesh (a closed .stl or .obj surface)");
    region.material = rr.string("material");
    if (!scene.materials.count(region.material))
      rr.fail("material", "names no material under materials: '" + region.material + "'");
    rr.finish();
    out.push_back(std::move(region));
  }
  return out;
}

sim::Material readMaterial(MapReader& r, const std::string& name) {
  sim::Material m;
  const bool young = r.has("youngs_modulus") || r.has("poisson_ratio");
  if (young) {
    const double e = r.positive("youngs_modulus");
    const double nu = r.number("poisson_ratio");
    if (!(nu > -1 && nu < 0.5)) r.fail("poisson_ratio", "must lie in (-1, 0.5), got " + shortNumber(nu));
    m = sim::Material::fromYoungPoisson(e, nu);
    r.allow("lambda");
    r.allow("mu");
    if (r.has("lambda") || r.has("mu")) r.fail("lambda", "cannot be given together with youngs_modulus/poisson_ratio");
  } else {
    m.lambda = r.number("lambda");
    m.mu = r.positive("mu");
    // Positive bulk modulus lambda + 2 mu / 3 keeps the energy positive definite.
    if (!(m.lambda + 2 * m.mu / 3 > 0))
      r.fail("lambda", "must exceed -2 mu / 3 = " + shortNumber(-2 * m.mu / 3) + " (positive bulk modulus), got " +
                           shortNumber(m.lambda));
  }
  m.name = name;
  // The elastic law (sim/material.hpp): the paper's St. Venant-Kirchhoff by default.
  const std::string model = r.string("model", "stvk");
  if (model == "stable_neo_hookean")
    m.model = sim::ElasticModel::StableNeoHookean;
  else if (model != "stvk")
    r.fail("model", "must be stvk or stable_neo_hookean, got '" + model + "'");
  m.psi = r.nonNegative("psi", 0);
  m.phi = r.number("phi", 0);
  if (m.phi + 2 * m.psi / 3 < 0)
    r.fail("phi", "must be at least -2 psi / 3 (non-negative bulk viscosity), got " + shortNumber(m.phi));
  m.density = r.positive("density");
  // At most one of the paper's force, a strength or a fracture energy (docs/toughness.md).
  const char* kinds[] = {"toughness", "strength", "fracture_energy"};
  double* values[] = {&m.toughness, &m.strength, &m.fractureEnergy};
  const char* given = nullptr;
  for (int k = 0; k < 3; ++k) {
    if (!r.has(kinds[k])) {
      r.allow(kinds[k]);
      continue;
    }
    if (given)
      r.fail(kinds[k], std::string("cannot be given together with ") + given +
                           ": give one of toughness (N, the paper's), strength (Pa) or fracture_energy (J/m^2)");
    given = kinds[k];
    *values[k] = r.numberOrInfinity(kinds[k], std::numeric_limits<double>::infinity());
    if (!(*values[k] > 0))
      r.fail(kinds[k], "must be > 0 (or .inf for unbreakable), got " + r.node()[kinds[k]].Scalar());
  }
  m.toughnessField = readToughnessField(r);
  if (m.toughnessField && !m.breakable())
    r.fail("toughness_field", "varies a toughness: give toughness, strength or fracture_energy too");
  r.finish();
  return m;
}

// integrator.mass_scaling: off | on | {target_fraction, max_added_mass} (sim/mass_scaling.hpp).
sim::MassScalingSettings readMassScaling(MapReader& ir) {
  sim::MassScalingSettings m;
  if (!ir.has("mass_scaling")) return m;
  if (!ir.node()["mass_scaling"].IsMap()) {
    m.enabled = ir.boolean("mass_scaling", true);
    return m;
  }
  MapReader r = ir.map("mass_scaling");
  m.targetFraction = r.positive("target_fraction", m.targetFraction);
  m.maxAddedMassFraction = r.nonNegative("max_added_mass", m.maxAddedMassFraction);
  if (m.maxAddedMassFraction > 1)
    r.fail("max_added_mass", "must be a fraction of the body's mass in [0, 1], got " +
                                 std::to_string(m.maxAddedMassFraction));
  r.finish();
  return m;
}

}  // namespace

int Scene::frameCount() const { return static_cast<int>(std::llround(duration * frameRate)); }

Scene loadScene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw inputError(path + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), path);
}

namespace {

YAML::Node parseYaml(const std::string& text, const std::string& path) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw inputError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

// name, duration, frame_rate, output, gravity: the top-level scalars.
void readTiming(MapReader& r, const std::string& path, Scene& s) {
  s.name = r.string("name", fs::path(path).stem().string());
  // The name is one folder under out/: it may not climb out of it or name another root.
  const bool separator = s.name.find_first_of(std::string("/\\\0", 3)) != std::string::npos;
  if (s.name.empty() || s.name == "." || s.name == ".." || separator)
    r.fail("name", "must be a plain folder name under out/ (no /, \\ or NUL, not . or ..; the file's stem when not "
                   "given), got '" + s.name + "'");
  s.duration = r.positive("duration", 1.0);
  s.frameRate = r.positive("frame_rate", 30.0);
  // Compared as doubles: 1e300 x 1e300 overflows the integer frameCount().
  if (!(s.duration * s.frameRate <= 1000000)) r.fail("duration", "times frame_rate gives more than a million frames");
  s.output = r.string("output", (fs::path("out") / s.name).string());
  if (r.has("outputs")) {
    std::vector<std::string> words;
    for (const YAML::Node& n : r.sequence("outputs"))
      words.push_back(n.IsScalar() ? n.Scalar() : describe(n));
    if (const auto e = parseOutputFormats(words, s.outputs)) r.fail("outputs", *e);
  }
  s.gravity = r.vec3("gravity", s.gravity);
}

void readIntegrator(MapReader& r, Scene& s) {
  if (!r.has("integrator")) {
    r.allow("integrator");
    return;
  }
  MapReader ir = r.map("integrator");
  const std::string method = ir.string("method", "auto");
  sim::Integrator chosen;
  if (method != "auto") {
    if (!sim::parseIntegrator(method, chosen))
      ir.fail("method", "must be auto, " + sim::integratorNames() + ", got '" + method + "'");
    s.integrator = chosen;
  }
  if (ir.has("time_step") && ir.node()["time_step"].IsScalar() && ir.node()["time_step"].Scalar() == "auto")
    ir.string("time_step");
  else
    s.timeStep = ir.positive("time_step", 0.0);
  if (s.timeStep > 0 && !(s.duration / s.timeStep <= kMaxSteps))
    ir.fail("time_step", "gives more than a billion steps for the duration " + shortNumber(s.duration) +
                             " s, got " + ir.node()["time_step"].Scalar());
  s.safety = ir.positive("safety", 0.0);
  if (s.safety > 1) ir.fail("safety", "must be in (0, 1], got " + shortNumber(s.safety));
  const std::string bound = ir.string("contact_bound", "in_reach");
  if (bound == "everywhere")
    s.contactBound = sim::ContactBound::Everywhere;
  else if (bound != "in_reach")
    ir.fail("contact_bound", "must be everywhere or in_reach, got '" + bound + "'");
  s.massScaling = readMassScaling(ir);
  ir.finish();
}

void readMaterials(MapReader& r, Scene& s) {
  MapReader mats = r.map("materials");
  for (auto it = mats.node().begin(); it != mats.node().end(); ++it) {
    const std::string name = it->first.Scalar();
    MapReader mr = mats.map(name);
    s.materials[name] = readMaterial(mr, name);
  }
  mats.finish();
}

sim::FixedRegion readFixedRegion(const std::string& path, const YAML::Node& node, const std::string& rp) {
  MapReader fr(path, node, rp);
  sim::FixedRegion f;
  if (fr.has("box")) {
    MapReader bx = fr.map("box");
    f.kind = sim::FixedRegion::Kind::Box;
    f.boxMin = bx.vec3("min");
    f.boxMax = bx.vec3("max");
    if ((f.boxMax.array() < f.boxMin.array()).any()) bx.fail("max", "must be >= min in every coordinate");
    bx.finish();
  } else if (fr.has("below")) {
    MapReader bl = fr.map("below");
    f.kind = sim::FixedRegion::Kind::BelowPlane;
    f.planeNormal = bl.vec3("normal", Vec3::UnitZ());
    if (f.planeNormal.norm() == 0) bl.fail("normal", "must not be the zero vector");
    f.planeNormal.normalize();
    f.planeOffset = bl.number("offset");
    bl.finish();
  } else {
    failAt(path, node, rp + " must have a box: {min, max} or a below: {normal, offset} region");
  }
  fr.finish();
  return f;
}

BodySpec readBody(const std::string& path, const YAML::Node& node, std::size_t i, const Scene& s,
                  std::size_t& shapes, std::set<std::string>& bodyNames) {
  MapReader br(path, node, "bodies[" + std::to_string(i) + "]");
  BodySpec b;
  b.where = br.where();
  b.name = br.string("name", "body" + std::to_string(i));
  if (!bodyNames.insert(b.name).second) br.fail("name", "repeats the name of another body: '" + b.name + "'");
  b.shape = readShape(path, br.get("shape"), br.keyPath("shape"), 0, shapes, s);
  if (b.shape.type == Shape::Type::TetFile && br.has("mesh_size"))
    br.fail("mesh_size", "is not used for a tetrahedral mesh file (its elements are the file's): remove it");
  b.meshSize = b.shape.type == Shape::Type::TetFile ? 0 : br.positive("mesh_size");
  // Far below any size a body can be meshed at (a 1e-8 m box already fails in
  // OpenCASCADE, measured); gmsh ignored 1e-12 and made 24 elements of a 1 m box.
  if (b.shape.type != Shape::Type::TetFile && b.meshSize < kMinMeshSize)
    br.fail("mesh_size", "must be at least " + shortNumber(kMinMeshSize) + " m, got " + br.node()["mesh_size"].Scalar());
  const std::string mesher = br.string("mesher", "gmsh");
  if (mesher != "gmsh" && mesher != "structured")
    br.fail("mesher", "must be gmsh (unstructured, the default) or structured (box shapes), got '" + mesher + "'");
  b.structured = mesher == "structured";
  if (b.structured && b.shape.type != Shape::Type::Box)
    br.fail("mesher", "structured meshes only a box shape (type: box)");
  b.material = br.string("material");
  if (!s.materials.count(b.material)) br.fail("material", "names no material under materials: '" + b.material + "'");
  if (br.has("regions")) b.regions = readRegions(br, s, shapes);
  b.placement = readPlacement(br);
  b.velocity = br.vec3("velocity", Vec3::Zero());
  b.angularVelocity = br.vec3("angular_velocity", Vec3::Zero());
  if (br.has("fixed")) {
    const auto regions = br.sequence("fixed");
    for (std::size_t k = 0; k < regions.size(); ++k)
      b.fixed.push_back(readFixedRegion(path, regions[k], br.keyPath("fixed") + "[" + std::to_string(k) + "]"));
  }
  br.finish();
  return b;
}

// Returns the body names (a set: a list of many aliased bodies must not cost n^2).
std::set<std::string> readBodies(MapReader& r, const std::string& path, Scene& s) {
  const auto bodies = r.sequence("bodies");
  if (bodies.empty()) r.fail("bodies", "must list at least one body");
  std::size_t shapes = 0;
  std::set<std::string> bodyNames;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    s.bodies.push_back(readBody(path, bodies[i], i, s, shapes, bodyNames));
  }
  return bodyNames;
}

void readRender(MapReader& r, const YAML::Node& root, const std::string& path, const std::set<std::string>& bodyNames,
                Scene& s) {
  if (r.has("render")) {
    const YAML::Node renderNode = r.get("render");
    s.render = loadRenderSpec(path, &renderNode);
  } else {
    s.render = loadRenderSpec(path, nullptr);
  }
  r.allow("render");
  for (const auto& [name, material] : s.render.bodyMaterials) {
    if (!bodyNames.count(name))
      failAt(path, root["render"]["bodies"][name], "render.bodies." + name + " names no body of the scene");
  }
  for (const auto& [name, material] : s.render.materialLooks) {
    if (!s.materials.count(name))
      failAt(path, root["render"]["by_material"][name],
             "render.by_material." + name + " names no material under materials:");
  }
}

void readLimits(MapReader& r, Scene& s) {
  if (!r.has("limits")) {
    r.allow("limits");
    return;
  }
  MapReader lr = r.map("limits");
  s.maxElements = static_cast<std::size_t>(lr.integer("max_elements", 0, 0, 2000000000));
  s.maxNodes = static_cast<std::size_t>(lr.integer("max_nodes", 0, 0, 2000000000));
  s.maxObstacles = static_cast<std::size_t>(lr.integer("max_obstacles", int(kDefaultMaxObstacles), 0, 1000000));
  lr.finish();
}

void readFracture(MapReader& r, Scene& s) {
  if (!r.has("fracture")) {
    r.allow("fracture");
    return;
  }
  MapReader fr = r.map("fracture");
  auto& remesh = s.fracture.remesh;
  remesh.snapDistance = fr.nonNegative("snap_distance", remesh.snapDistance);
  remesh.snapAngle = fr.nonNegative("snap_angle", remesh.snapAngle);
  remesh.minVolumeFraction = fr.nonNegative("min_volume_fraction", remesh.minVolumeFraction);
  if (remesh.minVolumeFraction >= 0.5) fr.fail("min_volume_fraction", "must be below 0.5");
  s.fracture.maxSplitsPerStep = fr.integer("max_splits_per_step", 0, 0, 1000000);
  s.fracture.separatePinched = fr.boolean("separate_pinched", s.fracture.separatePinched);
  s.fracture.initiationFactor = fr.number("initiation_factor", s.fracture.initiationFactor);
  if (!(s.fracture.initiationFactor >= 1)) fr.fail("initiation_factor", "must be at least 1 (1: the paper's rule)");
  s.fracture.regrowthPasses = fr.integer("regrowth_passes", 0, 0, 1000);
  fr.finish();
}

}  // namespace

// The sections in the order the README lists them; each reader names its own keys.
Scene parseScene(const std::string& text, const std::string& path) {
  const YAML::Node root = parseYaml(text, path);
  MapReader r(path, root, "");
  Scene s;
  s.file = path;
  readTiming(r, path, s);
  readIntegrator(r, s);
  readMaterials(r, s);
  const std::set<std::string> bodyNames = readBodies(r, path, s);
  readLimits(r, s);  // before the obstacles: their count is bounded by limits.max_obstacles
  loadObstacles(r, s.gravity, s.maxObstacles, s.obstacles, s.contact);
  readRender(r, root, path, bodyNames, s);
  readFracture(r, s);
  s.measure = loadProbe(r);
  r.finish();
  return s;
}

}  // namespace fracture::app
