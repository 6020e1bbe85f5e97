#include "app/run/obstacle_surface.hpp"

#include <cmath>

#include "collide/rigid_contact.hpp"

namespace fracture::app {

namespace {

using render::SurfaceMesh;

// A box: 8 corners, 12 triangles (each face its own 4 vertices, so normals stay crisp).
void addBox(SurfaceMesh& m, const sim::Vec3& half) {
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    const uint32_t base = static_cast<uint32_t>(m.positions.size());
    for (int k = 0; k < 4; ++k) {
      const int c = f[k];
      m.positions.push_back(Eigen::Vector3f(float((c & 1) ? half.x() : -half.x()), float((c & 2) ? half.y() : -half.y()),
                                            float((c & 4) ? half.z() : -half.z())));
    }
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
  }
}

// A latitude-longitude sphere fine enough to look round at frame size (48 x 24).
void addSphere(SurfaceMesh& m, double r) {
  const int slices = 48, stacks = 24;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * M_PI * j / slices;
      m.positions.push_back(Eigen::Vector3f(float(r * std::sin(theta) * std::cos(phi)),
                                            float(r * std::sin(theta) * std::sin(phi)), float(r * std::cos(theta))));
    }
  }
  auto id = [&](int i, int j) { return uint32_t(i * slices + (j % slices)); };
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      if (i > 0) m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      if (i + 1 < stacks) m.triangles.push_back({id(i, j + 1), id(i + 1, j), id(i + 1, j + 1)});
    }
}

}  // namespace

render::SurfaceMesh obstacleShape(const collide::RigidShape& shape) {
  SurfaceMesh m;
  m.material = -1;  // drawn by its tag
  switch (shape.type) {
    case collide::RigidShape::Type::Box: addBox(m, shape.halfExtents); break;
    case collide::RigidShape::Type::Sphere: addSphere(m, shape.radius); break;
    case collide::RigidShape::Type::Mesh:
      for (const sim::Vec3& v : shape.surface->vertices) m.positions.push_back(v.cast<float>());
      for (const auto& t : shape.surface->triangles) m.triangles.push_back({uint32_t(t[0]), uint32_t(t[1]), uint32_t(t[2])});
      break;
  }
  m.tags.assign(m.triangles.size(), render::SurfaceTag::Obstacle);
  return m;
}

render::SurfaceMesh placedObstacle(render::SurfaceMesh shape, const sim::Vec3& position,
                                   const Eigen::Quaterniond& orientation) {
  const Eigen::Matrix3f r = orientation.toRotationMatrix().cast<float>();
  const Eigen::Vector3f p = position.cast<float>();
  for (auto& x : shape.positions) x = r * x + p;
  return shape;
}

std::vector<render::SurfaceMesh> obstacleMeshes(const std::vector<collide::RigidContact*>& obstacles) {
  std::vector<render::SurfaceMesh> out;
  for (const collide::RigidContact* rigid : obstacles)
    out.push_back(placedObstacle(obstacleShape(rigid->settings().shape), rigid->pose().position,
                                 rigid->pose().orientation));
  return out;
}

}  // namespace fracture::app
