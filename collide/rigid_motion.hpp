#pragma once
// Rigid obstacles and projectiles: their shape, how they move (static, a scripted path,
// or a rigid body pushed by what it hits) and the integration of that motion.
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <vector>

#include "sim/tet_mesh.hpp"

namespace fracture::collide {

using sim::Mat3;
using sim::Vec3;

/// A closed, consistently oriented triangle surface in the shape's own frame.
struct TriangleSurfaceShape {
  std::vector<Vec3> vertices;                     ///< m
  std::vector<std::array<int32_t, 3>> triangles;  ///< counter-clockwise seen from outside
};

struct RigidShape {
  enum class Type { Box, Sphere, Mesh } type = Type::Sphere;
  Vec3 halfExtents = Vec3::Zero();  ///< Box: half edge lengths along its own axes, m
  double radius = 0;                ///< Sphere, m; Mesh: bounding radius about the origin
  std::shared_ptr<const TriangleSurfaceShape> surface;  ///< Mesh (static or scripted only)
  double volume() const;            ///< m^3
  double surfaceArea() const;       ///< m^2
  /// Inertia tensor per unit mass of the uniform solid about its centre, own frame, m^2.
  Mat3 unitInertia() const;
  /// Half extents of the world-axis box around the shape at that orientation, m.
  Vec3 worldHalfExtents(const Eigen::Quaterniond& orientation) const;
};

/// Where a rigid shape is and how fast it moves (world frame).
struct RigidPose {
  Vec3 position = Vec3::Zero();                                     ///< centre, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< world from shape
  Vec3 velocity = Vec3::Zero();                                     ///< of the centre, m/s
  Vec3 angularVelocity = Vec3::Zero();                              ///< rad/s
  Vec3 velocityAt(const Vec3& x) const { return velocity + angularVelocity.cross(x - position); }
};

struct RigidMotion {
  enum class Type {
    Static,    ///< never moves
    Linear,    ///< scripted: position + velocity t, turning at angularVelocity
    Pendulum,  ///< scripted: a wrecking ball on a rod of `length` from `pivot`
    Dynamic,   ///< a rigid body of `mass` under gravity and the contact forces
  } type = Type::Static;
  RigidPose initial;      ///< Static, Linear, Dynamic: pose and velocities at t = 0
  double mass = 0;        ///< Dynamic, kg
  Vec3 pivot = Vec3::Zero();
  double length = 0;      ///< Pendulum: pivot to centre, m
  double angle = 0;       ///< Pendulum: amplitude theta0, rad (released from rest there)
  Vec3 swingDirection = Vec3::UnitX();  ///< Pendulum: horizontal direction of positive angle
};

/// The scripted pose at time t (Static, Linear, Pendulum). The pendulum follows the
/// harmonic swing theta(t) = theta0 cos(w t), w = sqrt(|g| / length) (the small-angle
/// solution, exact as a script: it is a prescribed path, not a simulated one), hanging
/// along g: centre = pivot + length (sin theta d + cos theta g^), turned by theta about
/// g^ x d from its initial orientation (the orientation at theta = 0).
RigidPose scriptedPose(const RigidMotion& motion, const Vec3& gravity, double t);

/// A rigid body's state, advanced by semi-implicit (symplectic) Euler like the deformable
/// nodes: v += h (F / m + g), x += h v; L += h T, w = R I^-1 R^T L, q = exp(h w) q.
/// With the contact reaction applied at the contact points at the state before the step,
/// this keeps the total linear and angular momentum of bodies plus rigid body exact up to
/// rounding (sim::World integrates the nodes the same way).
struct RigidBodyState {
  RigidPose pose;
  double mass = 0;
  Mat3 inertiaBody = Mat3::Identity();  ///< about the centre, own frame, kg m^2
  /// Spin angular momentum about the centre, kg m^2/s: the state variable (w follows
  /// from it), so torque-free spin keeps it exactly even for a body whose inertia is not
  /// isotropic.
  Vec3 spin = Vec3::Zero();
  /// Sets mass, inertia and the spin that matches pose.angularVelocity.
  void initialize(const RigidPose& start, double mass, const Mat3& inertia);
  void advance(const Vec3& force, const Vec3& torque, const Vec3& gravity, double h);
  /// Kinetic plus gravitational energy (relative to the origin), J.
  double energy(const Vec3& gravity) const;
};

}  // namespace fracture::collide
