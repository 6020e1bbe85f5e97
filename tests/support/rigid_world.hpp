#pragma once
// Rigid obstacles and their mutual contact (collide/obstacle_contact.hpp) stepped as
// sim::World steps them (every addForces, then every advance), without deformable
// bodies; and the settings of the shapes the tests throw.
#include <algorithm>
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "collide/obstacle_contact.hpp"

namespace fracture::test {

inline collide::RigidObstacleSettings dynamicSphere(double radius, double density, const collide::Vec3& at,
                                                    const collide::Vec3& velocity) {
  collide::RigidObstacleSettings s;
  s.name = "ball";
  s.shape.type = collide::RigidShape::Type::Sphere;
  s.shape.radius = radius;
  s.motion.type = collide::RigidMotion::Type::Dynamic;
  s.motion.mass = density * s.shape.volume();
  s.motion.initial.position = at;
  s.motion.initial.velocity = velocity;
  return s;
}

inline collide::RigidObstacleSettings dynamicBox(const collide::Vec3& half, double density, const collide::Vec3& at,
                                                 const collide::Vec3& velocity) {
  collide::RigidObstacleSettings s;
  s.name = "box";
  s.shape.type = collide::RigidShape::Type::Box;
  s.shape.halfExtents = half;
  s.motion.type = collide::RigidMotion::Type::Dynamic;
  s.motion.mass = density * s.shape.volume();
  s.motion.initial.position = at;
  s.motion.initial.velocity = velocity;
  return s;
}

// A convex closed surface from its vertices and triangles in any winding: each triangle
// is turned to face away from the vertices' mean (outward for a convex solid).
inline std::shared_ptr<const collide::TriangleSurfaceShape> convexSurface(std::vector<collide::Vec3> vertices,
                                                                          std::vector<std::array<int32_t, 3>> triangles) {
  auto s = std::make_shared<collide::TriangleSurfaceShape>();
  collide::Vec3 mean = collide::Vec3::Zero();
  for (const auto& v : vertices) mean += v / double(vertices.size());
  for (auto& t : triangles) {
    const collide::Vec3 n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    if (n.dot(vertices[t[0]] - mean) < 0) std::swap(t[1], t[2]);
  }
  s->vertices = std::move(vertices);
  s->triangles = std::move(triangles);
  return s;
}

// The surface of the box [-half, half] (12 triangles).
inline std::shared_ptr<const collide::TriangleSurfaceShape> boxSurface(const collide::Vec3& half) {
  std::vector<collide::Vec3> v;
  for (int c = 0; c < 8; ++c) v.emplace_back(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z());
  return convexSurface(v, {{0, 1, 3}, {0, 3, 2}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                           {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 3, 7}, {1, 7, 5}});
}

// A ramp: the wedge over [-l, l] x [-w, w] rising from z = 0 at x = l to z = height at
// x = -l (8 triangles); its slope faces +x and up.
inline std::shared_ptr<const collide::TriangleSurfaceShape> rampSurface(double l, double w, double height) {
  return convexSurface({{-l, -w, 0}, {l, -w, 0}, {l, w, 0}, {-l, w, 0}, {-l, -w, height}, {-l, w, height}},
                       {{0, 1, 2}, {0, 2, 3}, {1, 2, 5}, {1, 5, 4}, {0, 3, 5}, {0, 5, 4}, {0, 1, 4}, {3, 2, 5}});
}

inline collide::RigidObstacleSettings meshObstacle(std::shared_ptr<const collide::TriangleSurfaceShape> surface) {
  collide::RigidObstacleSettings s;
  s.name = "mesh";
  s.shape.type = collide::RigidShape::Type::Mesh;
  for (const auto& v : surface->vertices) s.shape.radius = std::max(s.shape.radius, v.norm());
  s.shape.surface = std::move(surface);
  return s;
}

struct RigidWorld {
  std::vector<std::unique_ptr<collide::RigidContact>> obstacles;
  std::unique_ptr<collide::ObstacleContact> contact;
  double h = 1e-5, t = 0;
  RigidWorld(std::vector<collide::RigidObstacleSettings> settings, std::vector<collide::GroundSettings> planes) {
    std::vector<collide::RigidContact*> raw;
    for (auto& s : settings) {
      obstacles.push_back(std::make_unique<collide::RigidContact>(s));
      raw.push_back(obstacles.back().get());
    }
    contact = std::make_unique<collide::ObstacleContact>(raw, std::move(planes));
  }
  void step() {
    sim::NodeForces none;
    const std::span<const sim::Body> bodies;
    for (auto& o : obstacles) o->beginStep(h);  // as sim::World::stepBy
    contact->beginStep(h);
    for (auto& o : obstacles) o->addForces(bodies, t, none);
    contact->addForces(bodies, t, none);
    for (auto& o : obstacles) o->advance(bodies, t, h);
    contact->advance(bodies, t, h);
    t += h;
  }
  double energy() const {  // kinetic + gravity of every obstacle + contact, J
    double e = contact->potentialEnergy({});
    for (const auto& o : obstacles) e += o->rigidEnergy();
    return e;
  }
  const collide::RigidBodyState& body(int i) const { return obstacles[i]->state(); }
};

}  // namespace fracture::test
