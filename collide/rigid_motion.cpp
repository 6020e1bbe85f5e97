#include "collide/rigid_motion.hpp"

#include <cmath>

namespace fracture::collide {

double RigidShape::volume() const {
  if (type == Type::Sphere) return 4.0 / 3.0 * M_PI * radius * radius * radius;
  return 8 * halfExtents.prod();
}

double RigidShape::surfaceArea() const {
  if (type == Type::Sphere) return 4 * M_PI * radius * radius;
  const Vec3 e = 2 * halfExtents;
  return 2 * (e.x() * e.y() + e.y() * e.z() + e.x() * e.z());
}

Mat3 RigidShape::unitInertia() const {
  if (type == Type::Sphere) return Mat3::Identity() * (0.4 * radius * radius);
  const Vec3 e = 2 * halfExtents;  // I = m (b^2 + c^2) / 12 about each axis
  return Vec3(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y())
             .asDiagonal() *
         (1.0 / 12.0);
}

Vec3 RigidShape::worldHalfExtents(const Eigen::Quaterniond& q) const {
  if (type != Type::Box) return Vec3::Constant(radius);
  return q.toRotationMatrix().cwiseAbs() * halfExtents;
}

RigidPose scriptedPose(const RigidMotion& m, const Vec3& gravity, double t) {
  RigidPose p = m.initial;
  switch (m.type) {
    case RigidMotion::Type::Linear: {
      p.position = m.initial.position + t * m.initial.velocity;
      const double w = m.initial.angularVelocity.norm();
      if (w > 0)
        p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(w * t, m.initial.angularVelocity / w)) *
                        m.initial.orientation;
      break;
    }
    case RigidMotion::Type::Pendulum: {
      const double g = gravity.norm();
      const Vec3 down = g > 0 ? Vec3(gravity / g) : Vec3(-Vec3::UnitZ());
      const Vec3 d = (m.swingDirection - m.swingDirection.dot(down) * down).normalized();
      const Vec3 axis = down.cross(d);
      const double w = std::sqrt(g / m.length);
      const double theta = m.angle * std::cos(w * t);
      const double rate = -m.angle * w * std::sin(w * t);
      p.position = m.pivot + m.length * (std::sin(theta) * d + std::cos(theta) * down);
      p.velocity = m.length * rate * (std::cos(theta) * d - std::sin(theta) * down);
      p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, axis)) * m.initial.orientation;
      p.angularVelocity = rate * axis;
      break;
    }
    default:
      p.velocity.setZero();
      p.angularVelocity.setZero();
      break;
  }
  return p;
}

void RigidBodyState::initialize(const RigidPose& start, double m, const Mat3& inertia) {
  pose = start;
  mass = m;
  inertiaBody = inertia;
  const Mat3 r = pose.orientation.toRotationMatrix();
  spin = r * inertiaBody * r.transpose() * pose.angularVelocity;
}

void RigidBodyState::advance(const Vec3& force, const Vec3& torque, const Vec3& gravity, double h) {
  pose.velocity += h * (force / mass + gravity);
  pose.position += h * pose.velocity;
  const Mat3 r = pose.orientation.toRotationMatrix();
  spin += h * torque;
  pose.angularVelocity = r * inertiaBody.inverse() * r.transpose() * spin;
  const double w = pose.angularVelocity.norm();
  if (w > 0) {
    pose.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(h * w, pose.angularVelocity / w)) * pose.orientation;
    pose.orientation.normalize();
  }
}

double RigidBodyState::energy(const Vec3& gravity) const {
  return 0.5 * mass * pose.velocity.squaredNorm() + 0.5 * pose.angularVelocity.dot(spin) -
         mass * gravity.dot(pose.position);
}

}  // namespace fracture::collide
