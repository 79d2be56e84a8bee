#include "viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace settle::viewer {
namespace {

constexpr double kRadiansPerPixel = 0.008;
constexpr double kMaxPitch = 0.49 * std::numbers::pi;  // short of straight down or up, where "up" is undefined

}  // namespace

void OrbitCamera::frame(const Eigen::AlignedBox3d& bounds, double aspect) {
  const render::Camera c = render::frameCamera(bounds, render::CameraView::Iso, aspect);
  const Vec3 d = c.eye - c.target;
  target_ = framed_target_ = c.target;
  distance_ = framed_distance_ = d.norm();
  radius_ = bounds.isEmpty() ? 0.5 : std::max(0.5 * bounds.diagonal().norm(), 1e-6);
  yaw_ = std::atan2(d.y(), d.x());
  pitch_ = std::asin(std::clamp(d.z() / distance_, -1.0, 1.0));
  fov_y_ = c.fov_y;
}

void OrbitCamera::orbit(double dx, double dy) {
  yaw_ -= dx * kRadiansPerPixel;
  pitch_ = std::clamp(pitch_ + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(double dx, double dy, int height) {
  const render::Camera c = camera();
  const Vec3 f = (c.target - c.eye).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
  // a pixel at the target's depth spans this much of the world
  const double per_pixel = 2.0 * distance_ * std::tan(0.5 * fov_y_) / std::max(height, 1);
  target_ += (-dx * s + dy * u) * per_pixel;
}

void OrbitCamera::zoom(double steps) {
  distance_ = std::clamp(distance_ * std::pow(0.85, steps), framed_distance_ / 100, framed_distance_ * 100);
}

render::Camera OrbitCamera::camera() const {
  render::Camera c;
  c.fov_y = fov_y_;
  c.target = target_;
  c.up = Vec3(0, 0, 1);
  c.eye = target_ +
          distance_ * Vec3(std::cos(pitch_) * std::cos(yaw_), std::cos(pitch_) * std::sin(yaw_), std::sin(pitch_));
  // the scene's sphere (grown by the grid's reach) stays between the planes however far the target has moved
  const double reach = 3.0 * radius_ + (target_ - framed_target_).norm();
  c.near_plane = std::max(distance_ - reach, distance_ * 1e-3);
  c.far_plane = distance_ + reach + 10.0 * radius_;
  return c;
}

}  // namespace settle::viewer
