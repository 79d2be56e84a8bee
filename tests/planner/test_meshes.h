#pragma once
// Test meshes whose faces or sides have vertices inside them, as scanned and CAD meshes do (the shapes of
// settle/shapes.h have vertices on their corners and rims only).
#include <cmath>

#include "settle/mesh.h"

namespace settle::test {

/// The box [-half, half]^3 with each face an n x n grid of squares: (n - 1)^2 vertices inside each face, in its plane.
inline Mesh gridBox(int n, double half = 1.0) {
  Mesh m;
  m.name = "grid box";
  for (int axis = 0; axis < 3; ++axis)
    for (int side = -1; side <= 1; side += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t base = static_cast<uint32_t>(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Vec3 p;
          p[axis] = side * half;
          p[u] = half * (-1.0 + 2.0 * i / n);
          p[v] = half * (-1.0 + 2.0 * j / n);
          m.vertices.push_back(p);
        }
      auto at = [&](int i, int j) { return base + static_cast<uint32_t>(i * (n + 1) + j); };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          // (u, v, axis) is right-handed: counter-clockwise seen from +axis faces out on the + side
          if (side > 0) {
            m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
          } else {
            m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i + 1, j)});
            m.triangles.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1)});
          }
        }
    }
  finalizeMesh(m);
  return m;
}

/// A can of `segments` sides with `rings` loops of vertices along its axis (z, 0 to height): the vertices of its side
/// between the rims are smooth, as a scanned can's are (makeCylinder has vertices on its rims only).
inline Mesh ringedCan(double radius, double height, int segments, int rings) {
  Mesh m;
  m.name = "ringed can";
  for (int k = 0; k <= rings; ++k)
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      m.vertices.push_back({radius * std::cos(a), radius * std::sin(a), height * k / rings});
    }
  const auto bottom = static_cast<uint32_t>(m.vertices.size());
  m.vertices.push_back({0, 0, 0});
  m.vertices.push_back({0, 0, height});
  auto at = [&](int k, int s) { return static_cast<uint32_t>(k * segments + s % segments); };
  for (int k = 0; k < rings; ++k)
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({at(k, s), at(k, s + 1), at(k + 1, s + 1)});
      m.triangles.push_back({at(k, s), at(k + 1, s + 1), at(k + 1, s)});
    }
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({bottom, at(0, s + 1), at(0, s)});
    m.triangles.push_back({bottom + 1, at(rings, s), at(rings, s + 1)});
  }
  finalizeMesh(m);
  return m;
}

}  // namespace settle::test
