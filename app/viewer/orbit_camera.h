#pragma once
// The viewer's camera: it orbits a target (yaw about the world's Z, pitch above the ground), pans, and zooms, driven
// by mouse moves in pixels. Framing starts where settle snapshot's iso view does, so a scene opens as its pictures
// look.
#include <Eigen/Geometry>

#include "settle/render/camera.h"

namespace settle::viewer {

class OrbitCamera {
 public:
  /// Frames `bounds` as render::frameCamera(bounds, iso, aspect) does.
  void frame(const Eigen::AlignedBox3d& bounds, double aspect);
  /// Turns about the target: dx pixels to the right turn the scene right, dy pixels up tilt it toward the viewer.
  void orbit(double dx, double dy);
  /// Moves the target with the picture: the point under the cursor follows it, in a window `height` pixels high.
  void pan(double dx, double dy, int height);
  /// Wheel steps: positive comes closer (each step 15%); the distance stays within 1/100 to 100 times the framing.
  void zoom(double steps);

  render::Camera camera() const;
  const Vec3& target() const { return target_; }
  double distance() const { return distance_; }

 private:
  Vec3 target_ = Vec3::Zero(), framed_target_ = Vec3::Zero();
  double distance_ = 1, framed_distance_ = 1, radius_ = 0.5;
  double yaw_ = 0, pitch_ = 0.5;  // radians: yaw of the eye about +Z from +X, pitch above the XY plane
  double fov_y_ = 0.5236;
};

}  // namespace settle::viewer
