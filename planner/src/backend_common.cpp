#include <algorithm>
#include <cmath>
#include <string>

#include "backend_internal.h"
#include "settle/error.h"

namespace settle {

std::string_view contactKindName(ContactKind kind) {
  switch (kind) {
    case ContactKind::VertexFace: return "vertex_face";
    case ContactKind::FaceVertex: return "face_vertex";
    case ContactKind::EdgeEdge: return "edge_edge";
  }
  return "unknown";
}

ContactKind parseContactKind(std::string_view name) {
  if (name == "vertex_face") return ContactKind::VertexFace;
  if (name == "face_vertex") return ContactKind::FaceVertex;
  if (name == "edge_edge") return ContactKind::EdgeEdge;
  throw Error("unknown contact kind '" + std::string(name) + "'");
}

double defaultTolerance(const Mesh& a, const Mesh& b, double relative) {
  return relative * std::max(a.diagonal(), b.diagonal());
}

namespace detail {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }
bool finite(const Pose& p) { return p.matrix().allFinite(); }

void checkCommon(MeshId moving, MeshId fixed, const Pose& mp, const Pose& fp, size_t mesh_count) {
  if (moving >= mesh_count || fixed >= mesh_count) throw Error("query names a mesh that was never added");
  if (!finite(mp) || !finite(fp)) throw Error("query pose is not finite");
}

void checkUnit(const Vec3& v, const char* what) {
  if (!finite(v) || std::abs(v.norm() - 1.0) > 1e-9) throw Error(std::string(what) + " must be a finite unit vector");
}

}  // namespace

void checkQuery(const TranslationQuery& q, size_t mesh_count) {
  checkCommon(q.moving, q.fixed, q.moving_pose, q.fixed_pose, mesh_count);
  checkUnit(q.direction, "translation direction");
  if (std::isnan(q.max_distance) || q.max_distance < 0) throw Error("max distance must be >= 0");
}

void checkQuery(const RotationQuery& q, size_t mesh_count) {
  checkCommon(q.moving, q.fixed, q.moving_pose, q.fixed_pose, mesh_count);
  checkUnit(q.axis, "rotation axis");
  if (!finite(q.axis_point)) throw Error("rotation axis point is not finite");
  if (!std::isfinite(q.max_angle) || q.max_angle < 0 || q.max_angle > 2 * M_PI)
    throw Error("max angle must be in [0, 2 pi]");
}

void checkQuery(const ContactQuery& q, size_t mesh_count) {
  checkCommon(q.moving, q.fixed, q.moving_pose, q.fixed_pose, mesh_count);
  if (!(q.tolerance >= 0) || !std::isfinite(q.tolerance)) throw Error("contact tolerance must be >= 0");
}

Contacts finishContacts(std::vector<geo::RawContact> raw, const Pose& fixed_pose, double tol) {
  std::sort(raw.begin(), raw.end(), [](const geo::RawContact& a, const geo::RawContact& b) {
    if (a.kind != b.kind) return a.kind < b.kind;
    if (a.moving_feature != b.moving_feature) return a.moving_feature < b.moving_feature;
    return a.fixed_feature < b.fixed_feature;
  });
  raw.erase(std::unique(raw.begin(), raw.end(),
                        [](const geo::RawContact& a, const geo::RawContact& b) {
                          return a.kind == b.kind && a.moving_feature == b.moving_feature &&
                                 a.fixed_feature == b.fixed_feature;
                        }),
            raw.end());
  Contacts out;
  std::vector<Vec3> normal_sums;
  for (const geo::RawContact& r : raw) {
    const Vec3 p = fixed_pose * toVec3(r.point);
    const Vec3 n = fixed_pose.linear() * toVec3(r.normal);
    auto same = std::find_if(out.begin(), out.end(), [&](const Contact& c) { return (c.point - p).norm() <= tol; });
    if (same != out.end()) {
      normal_sums[same - out.begin()] += n;
      continue;
    }
    out.push_back({p, n, static_cast<ContactKind>(r.kind), static_cast<int>(r.moving_feature),
                   static_cast<int>(r.fixed_feature)});
    normal_sums.push_back(n);
  }
  for (size_t i = 0; i < out.size(); ++i)
    if (normal_sums[i].norm() > 0) out[i].normal = normal_sums[i].normalized();
  return out;
}

}  // namespace detail
}  // namespace settle
