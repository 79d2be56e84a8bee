#pragma once
// A perspective camera framed on a draw list's bounds. World is Z up; views look at the scene's centre.
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "settle/types.h"

namespace settle::render {

enum class CameraView { Iso, Front, Side, Top, Fit };

/// Parses iso, front, side, top or fit; throws settle::Error naming `option` otherwise.
CameraView parseCameraView(std::string_view name, std::string_view option = "--camera");
std::string_view cameraViewName(CameraView view);

struct Camera {
  Vec3 eye{1, -1, 1};
  Vec3 target{0, 0, 0};
  Vec3 up{0, 0, 1};
  double fov_y = 0.5236;  // radians (30 degrees)
  double near_plane = 0.01, far_plane = 100;

  Eigen::Matrix4d view() const;
  Eigen::Matrix4d projection(double aspect) const;
  /// Pixel coordinates (x right, y down, origin top-left) and NDC depth of a world point; z > 1 when behind.
  Eigen::Vector3d project(const Vec3& world, int width, int height) const;
};

/// iso: from front-right-above; front: from -Y; side: from +X; top: from +Z (Y up in the image); fit: iso, framed
/// tightly to the bounds' projection for this aspect ratio. The others frame the bounding sphere, so a scene keeps its
/// size when only its orientation changes.
Camera frameCamera(const Eigen::AlignedBox3d& bounds, CameraView view, double aspect);

}  // namespace settle::render
