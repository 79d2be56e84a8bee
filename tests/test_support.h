#pragma once
// Helpers shared by the tests: test data paths, small meshes, and a matrix comparison.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "settle/mesh.h"
#include "settle/shapes.h"

namespace settle::test {

/// ../shared/data, or empty when it is absent.
inline std::filesystem::path dataDir() {
  std::filesystem::path p = SETTLE_DATA_DIR;
  return std::filesystem::exists(p) ? p : std::filesystem::path{};
}

#define SETTLE_REQUIRE_DATA()                                                                  \
  do {                                                                                         \
    if (settle::test::dataDir().empty()) GTEST_SKIP() << "test data ../shared/data is absent"; \
  } while (0)

template <class A, class B>
void expectNear(const A& a, const B& b, double tol) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "at (" << i << "," << j << ")";
}

}  // namespace settle::test
