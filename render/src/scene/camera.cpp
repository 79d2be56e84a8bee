#include "settle/render/camera.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "settle/error.h"

namespace settle::render {

CameraView parseCameraView(std::string_view name, std::string_view option) {
  if (name == "iso") return CameraView::Iso;
  if (name == "front") return CameraView::Front;
  if (name == "side") return CameraView::Side;
  if (name == "top") return CameraView::Top;
  if (name == "fit") return CameraView::Fit;
  throw Error(std::string(option) + ": unknown camera '" + std::string(name) + "' (expected iso, front, side, top or fit)");
}

std::string_view cameraViewName(CameraView view) {
  switch (view) {
    case CameraView::Iso: return "iso";
    case CameraView::Front: return "front";
    case CameraView::Side: return "side";
    case CameraView::Top: return "top";
    case CameraView::Fit: return "fit";
  }
  return "iso";
}

Eigen::Matrix4d Camera::view() const {
  const Vec3 f = (target - eye).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
  const double t = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = t / aspect;
  p(1, 1) = t;
  p(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
  p(2, 3) = -2.0 * far_plane * near_plane / (far_plane - near_plane);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Vector3d Camera::project(const Vec3& world, int width, int height) const {
  const Eigen::Vector4d clip = projection(double(width) / height) * view() * world.homogeneous();
  if (clip.w() <= 1e-12) return {0, 0, 2};
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() * 0.5 + 0.5) * width, (0.5 - ndc.y() * 0.5) * height, ndc.z()};
}

namespace {

Vec3 viewDirection(CameraView view) {  // from the target toward the eye
  switch (view) {
    case CameraView::Front: return {0, -1, 0.0};
    case CameraView::Side: return {1, 0, 0.0};
    case CameraView::Top: return {0, 0, 1};
    case CameraView::Iso:
    case CameraView::Fit: break;
  }
  return Vec3(1.0, -1.3, 1.1).normalized();
}

}  // namespace

Camera frameCamera(const Eigen::AlignedBox3d& bounds_in, CameraView view, double aspect) {
  Eigen::AlignedBox3d bounds = bounds_in;
  if (bounds.isEmpty()) bounds = Eigen::AlignedBox3d(Vec3::Constant(-0.5), Vec3::Constant(0.5));
  Camera cam;
  const Vec3 dir = viewDirection(view);
  cam.up = view == CameraView::Top ? Vec3(0, 1, 0) : Vec3(0, 0, 1);
  cam.target = bounds.center();
  const double radius = std::max(0.5 * bounds.diagonal().norm(), 1e-6);
  // the sphere fits the narrower of the two fields of view
  const double half_y = 0.5 * cam.fov_y;
  const double half_x = std::atan(std::tan(half_y) * aspect);
  double distance = 1.08 * radius / std::sin(std::min(half_x, half_y));
  if (view == CameraView::Fit) {
    // pull in until the box's projected corners touch the frame, with a margin
    cam.eye = cam.target + dir * distance;
    const Vec3 f = -dir, s = f.cross(cam.up).normalized(), u = s.cross(f);
    double needed = 0;
    for (int i = 0; i < 8; ++i) {
      const Vec3 c = bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)) - cam.target;
      const double along = c.dot(f), x = std::abs(c.dot(s)), y = std::abs(c.dot(u));
      needed = std::max({needed, x * 1.06 / std::tan(half_x) - along, y * 1.06 / std::tan(half_y) - along});
    }
    distance = std::max(needed, radius * 1.02);
  }
  cam.eye = cam.target + dir * distance;
  // the grid reaches past the bounds; depth precision is ample at 24 bits
  cam.near_plane = std::max(distance - 3.0 * radius, distance * 1e-2);
  cam.far_plane = distance + 3.0 * radius;
  return cam;
}

}  // namespace settle::render
