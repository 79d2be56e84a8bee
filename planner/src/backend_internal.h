#pragma once
// Conversions between the Eigen host types and the plain geometry types, shared by the backends.
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "settle/backend.h"
#include "settle/error.h"
#include "settle/geometry/queries.h"

namespace settle::detail {

inline geo::V3<double> toV3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 toVec3(const geo::V3<double>& v) { return {v.x, v.y, v.z}; }

inline geo::Box3<double> boxOf(std::initializer_list<geo::V3<double>> points) {
  geo::Box3<double> b{*points.begin(), *points.begin()};
  for (const auto& p : points) geo::growBox(b, p);
  return b;
}

inline geo::Rigid<double> toRigid(const Pose& pose) {
  geo::Rigid<double> r;
  const Mat3 m = pose.linear();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.r[3 * i + j] = m(i, j);
  r.t = toV3(pose.translation());
  return r;
}

/// Contacts in world coordinates, sorted by kind and features, with those closer than tol to an earlier one merged
/// (normals summed). raw is in the fixed mesh's frame.
Contacts finishContacts(std::vector<geo::RawContact> raw, const Pose& fixed_pose, double tol);

/// Throws settle::Error for a non-unit direction or axis, a negative limit, or non-finite input.
void checkQuery(const TranslationQuery& q, size_t mesh_count);
void checkQuery(const RotationQuery& q, size_t mesh_count);
void checkQuery(const ContactQuery& q, size_t mesh_count);

/// A batch's checks: one answer slot per query, and every query as checkQuery asks (`what` names the call).
template <class Query, class Answer>
void checkBatch(std::span<const Query> queries, std::span<Answer> out, size_t mesh_count, const char* what) {
  if (out.size() != queries.size()) throw Error(std::string(what) + ": output size differs from the batch");
  for (const Query& q : queries) checkQuery(q, mesh_count);
}

}  // namespace settle::detail
