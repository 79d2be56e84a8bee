#pragma once
// Where the placement trees start: points of the area visible from above on an even grid, and object orientations.
#include <vector>

#include "settle/mesh.h"
#include "settle/placement.h"

namespace settle {

/// Points of `area` hit first by rays along `gravity` from above, on a grid of `spacing` over the area as seen against
/// gravity, so a box's floor counts and the underside of a shelf does not. Throws settle::Error for a spacing that
/// would give more than a million points.
std::vector<Vec3> visibleAreaPoints(const Mesh& area, const Vec3& gravity, double spacing);

/// The given orientation first, then `extra` more: each of the six faces of the object's frame turned down, then the
/// same turned about gravity, so that results do not hang on how the file was oriented.
std::vector<Mat3> initialOrientations(const Mat3& given, const Vec3& gravity, int extra);

/// The object's centre of mass in its own frame, by the chosen estimate (the volume centroid needs a closed mesh and
/// falls back to the surface centroid otherwise).
Vec3 centreOfMass(const Mesh& object, CentreOfMass how);

}  // namespace settle
