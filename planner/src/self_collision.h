#pragma once
// Links of a hand crossing each other (a finger closing through its neighbour): the link pairs worth checking, and
// the check. Internal to the grasp planner.
//
// Not checked: a joint's parent and child, which touch at the joint by design, and pairs that already cross with the
// hand open in one of its presets (meshes of neighbouring links that overlap in the model itself, as in the
// MoveIt setup assistant's "default" collisions); every other pair must not cross (mesh_intersection.h).
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "settle/gripper.h"

namespace settle::detail {

using LinkPairs = std::vector<std::pair<int, int>>;

/// Pairs of links with meshes (first < second) to check, given the presets the hand opens in.
LinkPairs selfCollisionPairs(const Gripper& gripper, const std::vector<std::string>& presets, double tol);

/// The first pair of `pairs` whose links cross at `poses` (one per link, linkPoses()), or {-1, -1}.
std::pair<int, int> crossingLinks(const Gripper& gripper, std::span<const Pose> poses, const LinkPairs& pairs,
                                  double tol);

}  // namespace settle::detail
