#pragma once
// The Eigen poses and vectors of the tests as the plain types the geometry headers take (what the backends'
// detail::toRigid and toV3 do inside the library).
#include "settle/geometry/vec3.h"
#include "settle/types.h"

namespace settle::test {

inline geo::V3<double> v3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

inline geo::Rigid<double> rigid(const Pose& pose) {
  geo::Rigid<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.r[3 * i + j] = pose.linear()(i, j);
  r.t = v3(pose.translation());
  return r;
}

}  // namespace settle::test
