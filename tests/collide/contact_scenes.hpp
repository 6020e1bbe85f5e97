#pragma once
// Small worlds built in code for the contact tests: boxes of tets placed, turned and set
// moving.
#include <Eigen/Geometry>

#include "sim/world.hpp"
#include "support/box_mesh.hpp"

namespace fracture::collide::testing {

/// A body made of an nx x ny x nz box mesh of `size`, its min corner at `origin`, moving
/// with `velocity` (m/s), optionally turned by `rotation` about its centre.
inline sim::Body blockBody(const std::string& name, int nx, int ny, int nz, const sim::Vec3& size,
                           const sim::Material& material, const sim::Vec3& origin,
                           const sim::Vec3& velocity = sim::Vec3::Zero(),
                           const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  sim::Body b;
  b.name = name;
  b.material = material;
  b.mesh = test::boxMesh(nx, ny, nz, size, material, origin);
  const sim::Vec3 centre = origin + 0.5 * size;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    b.mesh.material[n] = centre + rotation * (b.mesh.material[n] - centre);
    b.mesh.world[n] = b.mesh.material[n];
    b.mesh.velocity[n] = velocity;
  }
  b.mesh.initialize(material);
  return b;
}

// Appends `other`'s nodes (material positions and velocities) and elements to `m`, as
// one body holds its fragments; returns the index of the first appended node.
inline int32_t appendMesh(sim::TetMesh& m, const sim::TetMesh& other) {
  const int32_t offset = static_cast<int32_t>(m.nodeCount());
  for (std::size_t n = 0; n < other.nodeCount(); ++n) {
    const int32_t id = m.addNode(other.material[n]);
    m.velocity[id] = other.velocity[n];
  }
  for (sim::Tet t : other.elements) {
    for (int32_t& i : t) i += offset;
    m.elements.push_back(t);
  }
  return offset;
}

inline sim::Vec3 linearMomentum(const sim::World& w) {
  sim::Vec3 p = sim::Vec3::Zero();
  for (const sim::Body& b : w.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) p += b.mesh.mass[n] * b.mesh.velocity[n];
  return p;
}

inline sim::Vec3 angularMomentum(const sim::World& w, const sim::Vec3& about) {
  sim::Vec3 l = sim::Vec3::Zero();
  for (const sim::Body& b : w.bodies)
    for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n)
      l += (b.mesh.world[n] - about).cross(b.mesh.mass[n] * b.mesh.velocity[n]);
  return l;
}

inline sim::Vec3 centreOfMass(const sim::Body& b) {
  sim::Vec3 c = sim::Vec3::Zero();
  double m = 0;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    c += b.mesh.mass[n] * b.mesh.world[n];
    m += b.mesh.mass[n];
  }
  return c / m;
}

inline sim::Vec3 bodyVelocity(const sim::Body& b) {
  sim::Vec3 p = sim::Vec3::Zero();
  double m = 0;
  for (std::size_t n = 0; n < b.mesh.nodeCount(); ++n) {
    p += b.mesh.mass[n] * b.mesh.velocity[n];
    m += b.mesh.mass[n];
  }
  return p / m;
}

}  // namespace fracture::collide::testing
