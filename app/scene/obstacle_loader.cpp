#include "app/scene/obstacle_loader.hpp"

#include <cmath>
#include <filesystem>
#include <set>

namespace fracture::app {

namespace {

using sim::Vec3;
using collide::RigidMotion;
using collide::RigidShape;

// `key: auto` or a positive number (0 means automatic).
double autoOrPositive(MapReader& r, const std::string& key) {
  if (r.has(key) && r.node()[key].IsScalar() && r.node()[key].Scalar() == "auto") {
    r.string(key);
    return 0.0;
  }
  return r.positive(key, 0.0);
}

Eigen::Quaterniond readOrientation(MapReader& parent) {
  if (!parent.has("orientation")) {
    parent.allow("orientation");
    return Eigen::Quaterniond::Identity();
  }
  MapReader r = parent.map("orientation");
  const Vec3 axis = r.vec3("axis");
  if (axis.norm() == 0) r.fail("axis", "must not be the zero vector");
  const double angle = r.has("angle_deg") ? r.number("angle_deg") * M_PI / 180 : r.number("angle", 0.0);
  r.allow("angle_deg");
  r.finish();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

void readPenalty(MapReader& r, double& stiffness, double& damping, double& friction) {
  stiffness = autoOrPositive(r, "stiffness");
  damping = r.nonNegative("damping", damping);
  friction = r.nonNegative("friction", friction);
}

// `restitution` (collide/restitution.hpp): the same key, range and default for every obstacle.
void readRestitution(MapReader& r, double& restitution) {
  restitution = r.number("restitution", restitution);
  if (!(restitution >= 0 && restitution <= 1))
    r.fail("restitution", "must be between 0 and 1 (the share of normal speed a piece keeps; 1: no restitution damper)");
}

ObstacleSpec readPlane(MapReader& r) {
  ObstacleSpec o;
  o.type = ObstacleSpec::Type::Plane;
  const Vec3 point = r.vec3("point", Vec3::Zero());
  Vec3 normal = r.vec3("normal", Vec3::UnitZ());
  if (normal.norm() == 0) r.fail("normal", "must not be the zero vector");
  normal.normalize();
  o.ground.normal = normal;
  o.ground.offset = normal.dot(point);
  readPenalty(r, o.ground.stiffness, o.ground.damping, o.ground.friction);
  readRestitution(r, o.ground.restitution);
  // collide/rolling_resistance.hpp: dimensionless, 0 (the default) switches it off.
  o.ground.rollingResistance = r.nonNegative("rolling_resistance", o.ground.rollingResistance);
  return o;
}

void readMotion(MapReader& r, collide::RigidObstacleSettings& s) {
  RigidMotion& m = s.motion;
  const std::string motion = r.string("motion", "static");
  m.initial.orientation = readOrientation(r);
  if (motion == "pendulum") {
    m.type = RigidMotion::Type::Pendulum;
    if (r.has("position"))
      r.fail("position", "is set by pivot, length and angle for motion: pendulum; remove it");
    m.pivot = r.vec3("pivot");
    m.length = r.positive("length");
    if (r.has("angle_deg") && r.has("angle")) r.fail("angle", "cannot be given together with angle_deg");
    m.angle = r.has("angle_deg") ? r.number("angle_deg") * M_PI / 180 : r.number("angle");
    r.allow("angle_deg");
    if (!(std::abs(m.angle) < M_PI)) r.fail(r.has("angle_deg") ? "angle_deg" : "angle", "must be below 180 degrees in magnitude");
    m.swingDirection = r.vec3("swing_direction", Vec3::UnitX());
    const Vec3 g = s.gravity.norm() > 0 ? Vec3(s.gravity.normalized()) : Vec3(-Vec3::UnitZ());
    if ((m.swingDirection - m.swingDirection.dot(g) * g).norm() < 1e-9 * m.swingDirection.norm() ||
        m.swingDirection.norm() == 0)
      r.fail("swing_direction", "must have a horizontal part (perpendicular to gravity)");
    if (!(s.gravity.norm() > 0)) r.fail("motion", "pendulum needs a nonzero scene gravity (it sets the swing's rate)");
    return;
  }
  m.initial.position = r.vec3("position");
  if (motion == "static") {
    m.type = RigidMotion::Type::Static;
  } else if (motion == "linear") {
    m.type = RigidMotion::Type::Linear;
    m.initial.velocity = r.vec3("velocity");
    m.initial.angularVelocity = r.vec3("angular_velocity", Vec3::Zero());
  } else if (motion == "dynamic") {
    m.type = RigidMotion::Type::Dynamic;
    m.initial.velocity = r.vec3("velocity", Vec3::Zero());
    m.initial.angularVelocity = r.vec3("angular_velocity", Vec3::Zero());
    if (r.has("mass") == r.has("density"))
      r.fail(r.has("mass") ? "density" : "mass", "a dynamic obstacle needs exactly one of mass (kg) or density (kg/m^3)");
    m.mass = r.has("mass") ? r.positive("mass") : r.positive("density") * s.shape.volume();
    r.allow("mass");
    r.allow("density");
  } else {
    r.fail("motion", "must be static, linear, pendulum or dynamic, got '" + motion + "'");
  }
}

ObstacleSpec readRigid(MapReader& r, const std::string& type, const Vec3& gravity) {
  ObstacleSpec o;
  collide::RigidObstacleSettings& s = o.rigid;
  s.gravity = gravity;
  if (type == "box") {
    o.type = ObstacleSpec::Type::Box;
    s.shape.type = RigidShape::Type::Box;
    const Vec3 size = r.vec3("size");
    if ((size.array() <= 0).any()) r.fail("size", "must have three positive edge lengths");
    s.shape.halfExtents = 0.5 * size;
  } else if (type == "sphere") {
    o.type = ObstacleSpec::Type::Sphere;
    s.shape.type = RigidShape::Type::Sphere;
    s.shape.radius = r.positive("radius");
    // collide/rigid_contact.hpp: nodes (the default) or the overlap volume of a polytope.
    const std::string method = r.string("method", "nodes");
    if (method == "overlap_volume")
      s.sphereMethod = collide::RigidObstacleSettings::SphereMethod::OverlapVolume;
    else if (method != "nodes")
      r.fail("method", "must be nodes (each surface node pushed out) or overlap_volume (the elements' overlap "
                       "with the sphere as 320 tets), got '" + method + "'");
  } else {
    o.type = ObstacleSpec::Type::Mesh;
    s.shape.type = RigidShape::Type::Mesh;
    const std::string rel = r.string("path");
    const double scale = r.positive("scale", 1.0);
    namespace fs = std::filesystem;
    const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(r.file()).parent_path() / rel;
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) r.fail("path", "names a file that does not exist: " + p.string());
    const std::string ext = p.extension().string();
    if (ext != ".stl" && ext != ".STL" && ext != ".obj" && ext != ".OBJ")
      r.fail("path", "must name a closed .stl or .obj surface, got '" + rel + "'");
    // Read when the world is built (app/run/world_builder.cpp): the scene only names it.
    o.surfacePath = p.string();
    o.surfaceScale = scale;
  }
  readMotion(r, s);
  if (o.type == ObstacleSpec::Type::Mesh && s.motion.type == RigidMotion::Type::Dynamic)
    r.fail("motion", "dynamic needs a box or a sphere (a mesh obstacle can be static, linear or pendulum)");
  readPenalty(r, s.stiffness, s.damping, s.friction);
  readRestitution(r, s.restitution);
  // collide/obstacle_contact.hpp: dimensionless, 0 (the default) switches it off; only a
  // dynamic obstacle turns under its couple.
  if (r.has("rolling_resistance") && s.motion.type != RigidMotion::Type::Dynamic)
    r.fail("rolling_resistance", "applies only to an obstacle with motion: dynamic (it resists that obstacle's rolling)");
  s.rollingResistance = r.nonNegative("rolling_resistance", s.rollingResistance);
  return o;
}

void readContact(MapReader& r, ContactSpec& c) {
  c.where = r.where();
  collide::TetContactSettings& s = c.settings;
  readPenalty(r, s.stiffness, s.damping, s.friction);
  readRestitution(r, s.restitution);
  s.margin = autoOrPositive(r, "margin");
  const std::string law = r.string("law", "potential");
  if (law == "potential")
    s.law = collide::ContactLaw::Potential;
  else if (law == "paper")
    s.law = collide::ContactLaw::Paper;
  else
    r.fail("law", "must be potential (energy k V^2 / 2) or paper (force k V), got '" + law + "'");
  const std::string method = r.string("method", "overlap_volume");
  if (method == "overlap_volume")
    s.method = collide::TetContactSettings::Method::OverlapVolume;
  else if (method == "node_penetration")
    s.method = collide::TetContactSettings::Method::NodePenetration;
  else
    r.fail("method", "must be overlap_volume or node_penetration, got '" + method + "'");
  const std::string self = r.string("self", "auto");
  if (self == "auto")
    s.self = collide::TetContactSettings::Self::Breakable;
  else if (self == "always")
    s.self = collide::TetContactSettings::Self::All;
  else if (self == "never")
    s.self = collide::TetContactSettings::Self::None;
  else
    r.fail("self", "must be auto (bodies that can break), always or never, got '" + self + "'");
  r.finish();
}

}  // namespace

void loadObstacles(MapReader& root, const Vec3& gravity, std::size_t maxObstacles,
                   std::vector<ObstacleSpec>& obstacles, ContactSpec& contact) {
  if (root.has("obstacles")) {
    const auto items = root.sequence("obstacles");
    if (items.size() > maxObstacles)
      root.fail("obstacles", "lists " + std::to_string(items.size()) + " obstacles, more than limits.max_obstacles = " +
                                 std::to_string(maxObstacles) + ": merge them or raise limits.max_obstacles");
    std::set<std::string> rigidNames;  // a set: a long obstacle list must not cost n^2
    for (std::size_t i = 0; i < items.size(); ++i) {
      MapReader r(root.file(), items[i], "obstacles[" + std::to_string(i) + "]");
      const std::string type = r.string("type");
      const std::string name = r.string("name", "obstacle" + std::to_string(i));
      // Planes may share a name; no other obstacle may share one with any obstacle but a plane.
      if (type == "plane" ? rigidNames.count(name) > 0 : !rigidNames.insert(name).second)
        r.fail("name", "repeats the name of another obstacle: '" + name + "'");
      ObstacleSpec o;
      if (type == "plane")
        o = readPlane(r);
      else if (type == "box" || type == "sphere" || type == "mesh")
        o = readRigid(r, type, gravity);
      else
        r.fail("type", "must be plane, box, sphere or mesh, got '" + type + "'");
      o.rigid.name = name;
      o.where = r.where();
      r.finish();
      obstacles.push_back(std::move(o));
    }
  } else {
    root.allow("obstacles");
  }
  if (root.has("contact")) {
    MapReader c = root.map("contact");
    readContact(c, contact);
  } else {
    root.allow("contact");
  }
}

}  // namespace fracture::app
