#pragma once
// Pinhole camera shared by both backends, so a point lands on the same pixel whether
// it is ray traced or rasterized. Pixel coordinates: x right, y down, pixel (i, j)
// covers [i, i+1) x [j, j+1); the image centre is (width/2, height/2).

#include "render/render_settings.hpp"
#include "render/surface_mesh.hpp"

#include <Eigen/Core>

namespace fracture::render {

struct Ray {
  Eigen::Vector3f origin;     // world, m
  Eigen::Vector3f direction;  // world, unit length
};

class Camera {
 public:
  Camera(const CameraSettings& settings, int width, int height);

  // Ray through the continuous pixel position (px, py). Inline: called per sample.
  Ray generateRay(float px, float py) const {
    const float ndcX = 2.0f * px / float(width_) - 1.0f;
    const float ndcY = 1.0f - 2.0f * py / float(height_);
    const Eigen::Vector3f d =
        forward_ + (ndcX * tanHalfFovY_ * aspect_) * right_ + (ndcY * tanHalfFovY_) * up_;
    return {position_, d.normalized()};
  }
  // Pixel position of a world point; z of the result is the depth along the view
  // axis (m, > 0 in front of the camera).
  Eigen::Vector3f project(const Eigen::Vector3f& x_world) const;

  // OpenGL matrices that reproduce project(): clip = glProjection * glView * x.
  Eigen::Matrix4f glView() const;
  Eigen::Matrix4f glProjection(float zNear, float zFar) const;

  const Eigen::Vector3f& position() const { return position_; }
  const Eigen::Vector3f& forward() const { return forward_; }  // unit, world
  const Eigen::Vector3f& right() const { return right_; }      // unit, world, image +x
  const Eigen::Vector3f& up() const { return up_; }            // unit, world, image -y
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  Eigen::Vector3f position_, forward_, right_, up_;  // world; right/up/forward orthonormal
  float tanHalfFovY_;
  float aspect_;
  int width_, height_;
};

// A three-quarter view from above (azimuth -55 deg, elevation 28 deg about the bounds'
// centre) at a distance that keeps the whole bounding sphere in view with a margin.
CameraSettings defaultCamera(const Bounds& bounds, int width, int height,
                             float verticalFovDegrees = 35.0f);
// Camera i of n on a circle around the bounds' centre (a turntable), at the same
// elevation and distance as defaultCamera(); i = 0 is the default view.
CameraSettings orbitCamera(const Bounds& bounds, int i, int n, int width, int height,
                           float verticalFovDegrees = 35.0f, float elevationDegrees = 28.0f);

// The camera a backend uses for settings: Manual as given, Auto via defaultCamera().
Camera resolveCamera(const RenderSettings& settings, const Bounds& bounds);
// The camera resolveCamera() builds, as settings (Manual: settings.camera as given).
CameraSettings resolveCameraSettings(const RenderSettings& settings, const Bounds& bounds);

}  // namespace fracture::render
