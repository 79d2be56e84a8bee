#pragma once
// Runs a test on every CPU backend (kd-tree and brute force), as tests parameterised over devices do.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "settle/backend.h"
#include "settle/shapes.h"

namespace settle::test {

class BackendTest : public ::testing::TestWithParam<std::string> {
 protected:
  static constexpr double kTol = 1e-6;
  void SetUp() override {
    BackendOptions o;
    o.tolerance = kTol;
    backend_ = GetParam() == "cpu" ? makeCpuBackend(o) : makeBruteForceBackend(o);
  }

  Motion translate(MeshId m, MeshId f, const Pose& mp, const Vec3& d, double max = INFINITY) {
    TranslationQuery q{m, f, mp, Pose::Identity(), d.normalized(), max};
    Motion r;
    backend_->translate({&q, 1}, {&r, 1});
    return r;
  }
  Motion rotate(MeshId m, MeshId f, const Pose& mp, const Vec3& point, const Vec3& axis, double max = M_PI) {
    RotationQuery q{m, f, mp, Pose::Identity(), point, axis.normalized(), max};
    Motion r;
    backend_->rotate({&q, 1}, {&r, 1});
    return r;
  }
  Contacts contacts(MeshId m, MeshId f, const Pose& mp) {
    ContactQuery q{m, f, mp, Pose::Identity()};
    Contacts c;
    backend_->contacts({&q, 1}, {&c, 1});
    return c;
  }

  std::unique_ptr<QueryBackend> backend_;
};

inline Pose translation(double x, double y, double z) { return Pose(Eigen::Translation3d(x, y, z)); }
inline Pose rotation(double angle, const Vec3& axis) { return Pose(Eigen::AngleAxisd(angle, axis.normalized())); }

#define SETTLE_BACKENDS(Suite) \
  INSTANTIATE_TEST_SUITE_P(Cpu, Suite, ::testing::Values("cpu", "brute-force"), [](const auto& i) { \
    return i.param == "cpu" ? std::string("kdtree") : std::string("brute"); })

}  // namespace settle::test
