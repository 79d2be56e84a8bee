#pragma once
// Helpers shared by the tests: test data paths, temporary folders, brute-force mesh checks, a matrix comparison.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <unistd.h>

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

/// An empty folder of the test's own under gtest's temporary directory (the process id keeps parallel runs apart);
/// whatever a previous run left there is removed.
inline std::filesystem::path freshTempDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Whether p lies inside the closed mesh: the parity of the crossings of a ray, taken along three skew directions and
/// decided by majority, so a ray grazing an edge does not decide alone. Brute force, independent of the planner.
inline bool insideClosedMesh(const Mesh& m, const Vec3& p) {
  const Vec3 dirs[3] = {Vec3(0.5773, 0.5774, 0.5775).normalized(), Vec3(-0.31, 0.72, 0.62).normalized(),
                        Vec3(0.83, -0.41, 0.38).normalized()};
  int votes = 0;
  for (const Vec3& d : dirs) {
    int crossings = 0;
    for (const auto& t : m.triangles) {  // Moller-Trumbore
      const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
      const Vec3 e1 = b - a, e2 = c - a, h = d.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-18) continue;
      const Vec3 s = p - a;
      const double u = s.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Vec3 q = s.cross(e1);
      const double v = d.dot(q) / det;
      if (v < 0 || u + v > 1) continue;
      crossings += e2.dot(q) / det > 0;
    }
    votes += crossings % 2;
  }
  return votes >= 2;
}

/// The distance from p to the nearest triangle of the mesh, brute force.
inline double distanceToSurface(const Mesh& m, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : m.triangles) {
    const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
    // closest point on the triangle (Ericson 5.1.5), written out here to stay independent of the planner
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    Vec3 x;
    const Vec3 bp = p - b, cp = p - c;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp), d5 = ab.dot(cp), d6 = ac.dot(cp);
    const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d1 <= 0 && d2 <= 0) x = a;
    else if (d3 >= 0 && d4 <= d3) x = b;
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) x = a + (d1 / (d1 - d3)) * ab;
    else if (d6 >= 0 && d5 <= d6) x = c;
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) x = a + (d2 / (d2 - d6)) * ac;
    else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) x = b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    else x = a + (vb / (va + vb + vc)) * ab + (vc / (va + vb + vc)) * ac;
    best = std::min(best, (x - p).norm());
  }
  return best;
}

template <class A, class B>
void expectNear(const A& a, const B& b, double tol) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "at (" << i << "," << j << ")";
}

/// The meshes as one (finalized).
inline Mesh merged(const std::vector<Mesh>& parts) {
  Mesh m;
  m.name = "parts";
  for (const Mesh& p : parts) {
    const uint32_t base = uint32_t(m.vertices.size());
    m.vertices.insert(m.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& t : p.triangles) m.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
  finalizeMesh(m);
  return m;
}

}  // namespace settle::test
