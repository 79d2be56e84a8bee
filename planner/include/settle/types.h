#pragma once
// Eigen aliases used across the host code. Units are metres and radians.
#include <Eigen/Geometry>

namespace settle {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// A rigid pose: maps a mesh's own (file) coordinates into world coordinates.
using Pose = Eigen::Isometry3d;

}  // namespace settle
