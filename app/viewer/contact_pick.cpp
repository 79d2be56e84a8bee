#include "viewer/contact_pick.h"

#include <cmath>

namespace settle::viewer {

int pickPoint(const std::vector<Vec3>& points, const render::Camera& camera, int width, int height, double x, double y,
              double radius) {
  int best = -1;
  double best_d2 = 0, best_depth = 0;
  for (size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d p = camera.project(points[k], width, height);
    if (p.z() < -1 || p.z() > 1) continue;  // behind the eye, or past the far plane
    const double d2 = (p.x() - x) * (p.x() - x) + (p.y() - y) * (p.y() - y);
    if (d2 > radius * radius) continue;
    // within a pixel of each other two are as near: the one in front is the one seen
    const bool nearer = best < 0 || d2 < best_d2 - 1 || (std::abs(d2 - best_d2) <= 1 && p.z() < best_depth);
    if (nearer) best = int(k), best_d2 = d2, best_depth = p.z();
  }
  return best;
}

}  // namespace settle::viewer
