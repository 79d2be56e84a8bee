#include "settle/placement_ranking.h"

#include <algorithm>

namespace settle {

SamePose samePoseFor(double object_size) {
  SamePose s;
  s.distance = 0.05 * object_size;
  return s;
}

bool restSameWay(const Placement& a, const Placement& b, const SamePose& same) {
  if ((a.com - b.com).norm() >= same.distance) return false;
  const Eigen::AngleAxisd turn(Mat3(a.pose.linear().transpose() * b.pose.linear()));
  return turn.angle() < same.angle;
}

std::vector<Placement> rankDistinct(std::vector<Placement> placements, int top, const SamePose& same) {
  std::stable_sort(placements.begin(), placements.end(),
                   [](const Placement& a, const Placement& b) { return a.quality > b.quality; });
  std::vector<Placement> kept;
  for (Placement& p : placements) {
    if (static_cast<int>(kept.size()) >= top) break;
    // compared with the kept ones only: a chain of near neighbours does not merge into one
    const bool seen = std::any_of(kept.begin(), kept.end(), [&](const Placement& k) { return restSameWay(k, p, same); });
    if (seen) continue;
    p.rank = static_cast<int>(kept.size());
    kept.push_back(std::move(p));
  }
  return kept;
}

}  // namespace settle
