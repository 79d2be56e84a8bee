#pragma once
// Whether two posed meshes cross each other: an edge of one passing through a triangle of the other, deeper than a
// tolerance on both sides (touching is not crossing). An exact check for start poses and results, independent of the
// motion queries. Internal to the grasp planner.
#include "settle/mesh.h"

namespace settle::detail {

/// a at pose_a against b at pose_b (both into one frame). Meshes one inside the other without crossing surfaces are
/// not detected. tol: how far an edge must pass beyond a face, and stay inside its border, to count.
bool meshesCross(const Mesh& a, const Pose& pose_a, const Mesh& b, const Pose& pose_b, double tol);

}  // namespace settle::detail
