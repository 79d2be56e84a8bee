// Points of an area on a face or on a sharp edge of it, and the normals its surface allows there.
#include "settle/area_faces.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "backend_internal.h"

namespace settle {

AreaFaces::AreaFaces(const Mesh& area, double radius, double crease)
    : area_(area), radius_(radius), cos_crease_(std::cos(crease)) {
  std::vector<geo::Box3<double>> boxes;
  boxes.reserve(area.triangles.size());
  using detail::toV3;
  const auto& v = area.vertices;
  for (const auto& t : area.triangles) boxes.push_back(detail::boxOf({toV3(v[t[0]]), toV3(v[t[1]]), toV3(v[t[2]])}));
  triangles_ = KdTree::build(boxes, radius);
  boxes.clear();
  for (const MeshEdge& e : area.edges)
    if (e.face[1] < 0) {
      open_edge_ends_.push_back({v[e.v[0]], v[e.v[1]]});
      boxes.push_back(detail::boxOf({toV3(v[e.v[0]]), toV3(v[e.v[1]])}));
    }
  open_edges_ = KdTree::build(boxes, radius);
}

namespace {

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double triangleDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  if (n.squaredNorm() > 0) {
    const Vec3 q = p - n * (n.dot(p - a) / n.squaredNorm());
    if ((b - q).cross(c - q).dot(n) >= 0 && (c - q).cross(a - q).dot(n) >= 0 && (a - q).cross(b - q).dot(n) >= 0)
      return (p - q).norm();
  }
  return std::min({segmentDistance(p, a, b), segmentDistance(p, b, c), segmentDistance(p, c, a)});
}

}  // namespace

bool AreaFaces::onFace(const Vec3& p) const {
  const geo::Box3<double> at = detail::boxOf({detail::toV3(p)});
  bool near_open_edge = false;
  geo::queryBox(open_edges_.view(), at, [&](const uint32_t* prims, uint32_t count) {
    for (uint32_t i = 0; i < count && !near_open_edge; ++i) {
      const auto& e = open_edge_ends_[prims[i]];
      near_open_edge = segmentDistance(p, e[0], e[1]) <= radius_;
    }
  });
  if (near_open_edge) return false;
  bool any = false, creased = false;
  std::vector<Vec3> normals;
  geo::queryBox(triangles_.view(), at, [&](const uint32_t* prims, uint32_t count) {
    for (uint32_t i = 0; i < count && !creased; ++i) {
      const auto& t = area_.triangles[prims[i]];
      if (triangleDistance(p, area_.vertices[t[0]], area_.vertices[t[1]], area_.vertices[t[2]]) > radius_) continue;
      const Vec3& n = area_.face_normals[prims[i]];
      for (const Vec3& m : normals)
        if (n.dot(m) < cos_crease_) creased = true;
      normals.push_back(n);
      any = true;
    }
  });
  return any && !creased;
}

Vec3 AreaFaces::nearestNormal(const Vec3& p, const Vec3& wanted) const {
  std::vector<uint32_t> near;  // the faces within radius that face `wanted` (an object cannot push on a back face)
  geo::queryBox(triangles_.view(), detail::boxOf({detail::toV3(p)}), [&](const uint32_t* prims, uint32_t count) {
    for (uint32_t i = 0; i < count; ++i) {
      const auto& t = area_.triangles[prims[i]];
      if (area_.face_normals[prims[i]].dot(wanted) > 0 &&
          triangleDistance(p, area_.vertices[t[0]], area_.vertices[t[1]], area_.vertices[t[2]]) <= radius_)
        near.push_back(prims[i]);
    }
  });
  if (near.empty()) return wanted;
  Vec3 best = area_.face_normals[near[0]];
  for (uint32_t f : near)
    if (area_.face_normals[f].dot(wanted) > best.dot(wanted)) best = area_.face_normals[f];
  // arcs over the convex edges that two of these faces share, where p is within radius of that edge
  for (uint32_t f : near)
    for (uint32_t g : near) {
      const auto &a = area_.triangles[f], &b = area_.triangles[g];
      if (f == g) continue;
      std::array<uint32_t, 3> shared{};
      size_t count = 0;
      for (uint32_t v : a)
        if (std::find(b.begin(), b.end(), v) != b.end()) shared[count++] = v;
      if (count != 2) continue;
      const Vec3 &e0 = area_.vertices[shared[0]], &e1 = area_.vertices[shared[1]];
      uint32_t far = b[0];
      for (uint32_t v : b)
        if (v != shared[0] && v != shared[1]) far = v;
      const Vec3 &nf = area_.face_normals[f], &ng = area_.face_normals[g];
      if (nf.dot(area_.vertices[far] - e0) >= 0 || segmentDistance(p, e0, e1) > radius_) continue;  // not convex
      const Vec3 towards = ng - ng.dot(nf) * nf;
      if (towards.norm() < 1e-12) continue;
      const double span = std::atan2(nf.cross(ng).norm(), nf.dot(ng));
      const double angle = std::clamp(std::atan2(wanted.dot(towards.normalized()), wanted.dot(nf)), 0.0, span);
      const Vec3 candidate = std::cos(angle) * nf + std::sin(angle) * towards.normalized();
      if (candidate.dot(wanted) > best.dot(wanted)) best = candidate;
    }
  return best.normalized();
}

}  // namespace settle
