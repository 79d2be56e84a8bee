#include "viewer/picture_pick.h"

#include <cmath>
#include <limits>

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

PictureRay rayThrough(const render::Camera& camera, int width, int height, double x, double y) {
  const Eigen::Matrix4d unproject = (camera.projection(double(width) / height) * camera.view()).inverse();
  const double nx = 2 * x / width - 1, ny = 1 - 2 * y / height;
  auto at = [&](double z) {
    const Eigen::Vector4d p = unproject * Eigen::Vector4d(nx, ny, z, 1);
    return Vec3(p.head<3>() / p.w());
  };
  const Vec3 near = at(-1), far = at(1);
  return {near, (far - near).normalized()};
}

namespace {

// Moeller and Trumbore's ray-triangle test: the distance along the ray, or infinity when it misses.
double rayTriangle(const PictureRay& ray, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, p = ray.direction.cross(e2);
  const double det = e1.dot(p);
  constexpr double kMiss = std::numeric_limits<double>::infinity();
  if (std::abs(det) < 1e-18) return kMiss;  // parallel to the triangle
  const Vec3 s = ray.origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1) return kMiss;
  const Vec3 q = s.cross(e1);
  const double v = ray.direction.dot(q) / det;
  if (v < 0 || u + v > 1) return kMiss;
  const double t = e2.dot(q) / det;
  return t > 0 ? t : kMiss;
}

void meet(const render::PlacedMesh& m, const std::string& what, const PictureRay& ray, std::optional<MeshHit>& hit) {
  if (!m.mesh) return;
  // in the mesh's own frame: one transform of the ray, not of every vertex
  const Pose to_mesh = m.pose.inverse();
  const PictureRay local{to_mesh * ray.origin, to_mesh.linear() * ray.direction};  // rigid: lengths kept
  const Mesh& mesh = *m.mesh;
  for (const auto& t : mesh.triangles) {
    const double s = rayTriangle(local, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    if (s < (hit ? hit->distance : std::numeric_limits<double>::infinity()))
      hit = MeshHit{what, ray.origin + s * ray.direction, s};
  }
}

}  // namespace

std::optional<MeshHit> pickMesh(const render::SceneContent& content, const PictureRay& ray) {
  std::optional<MeshHit> hit;
  if (content.object) meet(*content.object, "object", ray, hit);
  if (content.area) meet(*content.area, "area", ray, hit);
  for (const render::PlacedMesh& link : content.gripper)
    meet(link, link.label.empty() ? "link" : "link " + link.label, ray, hit);
  return hit;
}

}  // namespace settle::viewer
