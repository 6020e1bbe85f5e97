#include "render/camera.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fracture::render {
namespace {

float radians(float degrees) { return degrees * std::numbers::pi_v<float> / 180.0f; }

// A view direction almost parallel to `up` has no defined roll; pick another up.
Eigen::Vector3f safeUp(const Eigen::Vector3f& forward, const Eigen::Vector3f& up) {
  if (forward.cross(up).norm() > 1e-4f * up.norm()) return up;
  return std::abs(forward.y()) < 0.9f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
}

}  // namespace

Camera::Camera(const CameraSettings& settings, int width, int height)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("render: image size must be positive");
  if (!(settings.verticalFovDegrees > 0.0f && settings.verticalFovDegrees < 179.0f))
    throw std::invalid_argument("render: camera vertical fov must be in (0, 179) degrees");
  const Eigen::Vector3f toTarget = settings.lookAt - settings.position;
  if (!(toTarget.norm() > 0.0f)) throw std::invalid_argument("render: camera lookAt equals position");
  position_ = settings.position;
  forward_ = toTarget.normalized();
  right_ = forward_.cross(safeUp(forward_, settings.up)).normalized();
  up_ = right_.cross(forward_);
  tanHalfFovY_ = std::tan(0.5f * radians(settings.verticalFovDegrees));
  aspect_ = float(width) / float(height);
}

Eigen::Vector3f Camera::project(const Eigen::Vector3f& x_world) const {
  const Eigen::Vector3f d = x_world - position_;
  const float depth = d.dot(forward_);
  const float ndcX = d.dot(right_) / (depth * tanHalfFovY_ * aspect_);
  const float ndcY = d.dot(up_) / (depth * tanHalfFovY_);
  return {0.5f * (ndcX + 1.0f) * float(width_), 0.5f * (1.0f - ndcY) * float(height_), depth};
}

Eigen::Matrix4f Camera::glView() const {
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = right_.transpose();
  view.block<1, 3>(1, 0) = up_.transpose();
  view.block<1, 3>(2, 0) = -forward_.transpose();
  view(0, 3) = -right_.dot(position_);
  view(1, 3) = -up_.dot(position_);
  view(2, 3) = forward_.dot(position_);
  return view;
}

Eigen::Matrix4f Camera::glProjection(float zNear, float zFar) const {
  const float f = 1.0f / tanHalfFovY_;
  Eigen::Matrix4f proj = Eigen::Matrix4f::Zero();
  proj(0, 0) = f / aspect_;
  proj(1, 1) = f;
  proj(2, 2) = (zFar + zNear) / (zNear - zFar);
  proj(2, 3) = 2.0f * zFar * zNear / (zNear - zFar);
  proj(3, 2) = -1.0f;
  return proj;
}

CameraSettings orbitCamera(const Bounds& bounds, int i, int n, int width, int height,
                           float verticalFovDegrees, float elevationDegrees) {
  if (n <= 0) throw std::invalid_argument("render: orbit camera needs n > 0 views");
  if (width <= 0 || height <= 0) throw std::invalid_argument("render: image size must be positive");
  const bool empty = bounds.empty() || !(bounds.radius() > 0.0f);
  const Eigen::Vector3f lo = empty ? Eigen::Vector3f::Constant(-0.5f) : bounds.min;
  const Eigen::Vector3f hi = empty ? Eigen::Vector3f::Constant(0.5f) : bounds.max;
  const Eigen::Vector3f center = 0.5f * (lo + hi);
  const float azimuth = radians(-55.0f) + 2.0f * std::numbers::pi_v<float> * float(i) / float(n);
  const float elevation = radians(elevationDegrees);
  const Eigen::Vector3f toEye(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                              std::sin(elevation));
  const Eigen::Vector3f forward = -toEye;
  const Eigen::Vector3f right = forward.cross(safeUp(forward, Eigen::Vector3f::UnitZ())).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  // Closest distance at which every corner of the box projects inside the frame with
  // 12% margin on each side: a corner at offset q needs |q.right| <= tanX (d + q.fwd).
  const float tanY = 0.88f * std::tan(0.5f * radians(verticalFovDegrees));
  const float tanX = tanY * float(width) / float(height);
  float distance = 0.0f;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3f q =
        Eigen::Vector3f((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z()) - center;
    distance = std::max({distance, std::abs(q.dot(right)) / tanX - q.dot(forward),
                         std::abs(q.dot(up)) / tanY - q.dot(forward)});
  }
  // Never inside the box: keep the eye beyond the bounding sphere.
  distance = std::max(distance, 1.05f * 0.5f * (hi - lo).norm());
  CameraSettings camera;
  camera.mode = CameraSettings::Mode::Manual;
  camera.lookAt = center;
  camera.position = center + distance * toEye;
  camera.up = Eigen::Vector3f::UnitZ();
  camera.verticalFovDegrees = verticalFovDegrees;
  return camera;
}

CameraSettings defaultCamera(const Bounds& bounds, int width, int height, float verticalFovDegrees) {
  return orbitCamera(bounds, 0, 1, width, height, verticalFovDegrees);
}

CameraSettings resolveCameraSettings(const RenderSettings& settings, const Bounds& bounds) {
  if (settings.camera.mode == CameraSettings::Mode::Manual) return settings.camera;
  return defaultCamera(bounds, settings.width, settings.height, settings.camera.verticalFovDegrees);
}

Camera resolveCamera(const RenderSettings& settings, const Bounds& bounds) {
  return Camera(resolveCameraSettings(settings, bounds), settings.width, settings.height);
}

}  // namespace fracture::render
