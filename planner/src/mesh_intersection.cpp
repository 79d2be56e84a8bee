#include "mesh_intersection.h"

#include <vector>

namespace settle::detail {
namespace {

struct Posed {
  std::vector<Vec3> v;
  const Mesh& m;
  Eigen::AlignedBox3d box;
  Posed(const Mesh& mesh, const Pose& pose) : m(mesh) {
    v.reserve(mesh.vertices.size());
    for (const Vec3& p : mesh.vertices) v.push_back(pose * p), box.extend(v.back());
  }
};

// Segment pq through triangle abc, by more than tol on both sides of its plane and inside its edges by tol.
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c, double tol) {
  Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  if (len <= 0) return false;
  n /= len;
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if (!((dp > tol && dq < -tol) || (dp < -tol && dq > tol))) return false;
  const Vec3 x = p + (dp / (dp - dq)) * (q - p);
  for (int k = 0; k < 3; ++k) {
    const Vec3& u = k == 0 ? a : (k == 1 ? b : c);
    const Vec3& w = k == 0 ? b : (k == 1 ? c : a);
    const Vec3 inward = n.cross(w - u).normalized();  // counter-clockwise about n: the inside is to the left
    if (inward.dot(x - u) < tol) return false;
  }
  return true;
}

bool edgesCross(const Posed& e, const Posed& t, double tol) {
  Eigen::AlignedBox3d overlap = e.box.intersection(t.box);
  if (overlap.isEmpty()) return false;
  overlap.extend(overlap.min() - Vec3::Constant(tol)).extend(overlap.max() + Vec3::Constant(tol));
  std::vector<int> tris;
  for (size_t i = 0; i < t.m.triangles.size(); ++i) {
    const auto& f = t.m.triangles[i];
    Eigen::AlignedBox3d b(t.v[f[0]]);
    b.extend(t.v[f[1]]).extend(t.v[f[2]]);
    if (b.intersects(overlap)) tris.push_back(static_cast<int>(i));
  }
  if (tris.empty()) return false;
  for (const MeshEdge& ed : e.m.edges) {
    const Vec3& p = e.v[ed.v[0]];
    const Vec3& q = e.v[ed.v[1]];
    Eigen::AlignedBox3d sb(p);
    sb.extend(q);
    if (!sb.intersects(overlap)) continue;
    for (int i : tris) {
      const auto& f = t.m.triangles[i];
      if (segmentCrossesTriangle(p, q, t.v[f[0]], t.v[f[1]], t.v[f[2]], tol)) return true;
    }
  }
  return false;
}

}  // namespace

bool meshesCross(const Mesh& a, const Pose& pose_a, const Mesh& b, const Pose& pose_b, double tol) {
  if (a.triangles.empty() || b.triangles.empty()) return false;
  const Posed pa(a, pose_a), pb(b, pose_b);
  return edgesCross(pa, pb, tol) || edgesCross(pb, pa, tol);
}

}  // namespace settle::detail
