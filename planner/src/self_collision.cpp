#include "self_collision.h"

#include <algorithm>

#include "mesh_intersection.h"

namespace settle::detail {

LinkPairs selfCollisionPairs(const Gripper& gripper, const std::vector<std::string>& presets, double tol) {
  const int n = static_cast<int>(gripper.links.size());
  std::vector<std::vector<Pose>> open;
  for (const std::string& p : presets.empty() ? std::vector<std::string>{""} : presets)
    open.push_back(linkPoses(gripper, openValues(gripper, p), Pose::Identity()));
  LinkPairs pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (gripper.links[i].mesh.triangles.empty() || gripper.links[j].mesh.triangles.empty()) continue;
      const bool joined = std::any_of(gripper.joints.begin(), gripper.joints.end(), [&](const GripperJoint& k) {
        return (k.parent_link == i && k.child_link == j) || (k.parent_link == j && k.child_link == i);
      });
      if (joined) continue;
      const bool by_design = std::any_of(open.begin(), open.end(), [&](const std::vector<Pose>& poses) {
        return meshesCross(gripper.links[i].mesh, poses[i], gripper.links[j].mesh, poses[j], tol);
      });
      if (!by_design) pairs.emplace_back(i, j);
    }
  return pairs;
}

std::pair<int, int> crossingLinks(const Gripper& gripper, std::span<const Pose> poses, const LinkPairs& pairs,
                                  double tol) {
  for (const auto& [i, j] : pairs)
    if (meshesCross(gripper.links[i].mesh, poses[i], gripper.links[j].mesh, poses[j], tol)) return {i, j};
  return {-1, -1};
}

}  // namespace settle::detail
