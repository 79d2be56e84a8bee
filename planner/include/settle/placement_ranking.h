#pragma once
// Ranking placements: best quality first, one placement per resting pose, so the top K are K distinct placements.
#include <vector>

#include "settle/placement.h"

namespace settle {

/// When two placements rest the same way: centres of mass (world frame) within `distance` metres and orientations
/// within `angle` radians of each other (the angle of the rotation taking one to the other). The centre of mass, not
/// the mesh frame's origin, which may lie far from the object, so that a small turn does not count as a move.
struct SamePose {
  double distance = 0.01;
  double angle = 5.0 * 3.14159265358979323846 / 180.0;
};

/// The default for an object of bounding-box diagonal `object_size`: a twentieth of it (1 cm for a 20 cm object),
/// and 5 degrees.
SamePose samePoseFor(double object_size);

/// Whether a and b rest the same way (pose and com of each).
bool restSameWay(const Placement& a, const Placement& b, const SamePose& same);

/// Sorts by quality, best first (ties keep their order), drops each placement that rests the same way as a better
/// one kept, keeps at most `top`, and numbers the ranks from 0.
std::vector<Placement> rankDistinct(std::vector<Placement> placements, int top, const SamePose& same);

}  // namespace settle
