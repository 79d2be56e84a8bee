// Primitive meshes, counter-clockwise seen from outside and finalized.
#include "settle/shapes.h"

#include <cmath>
#include <numbers>
#include <string>

#include "settle/error.h"

namespace settle {
namespace {

Mesh finish(Mesh mesh, std::string name) {
  mesh.name = std::move(name);
  finalizeMesh(mesh);
  return mesh;
}

uint32_t u32(int i) { return static_cast<uint32_t>(i); }

}  // namespace

Mesh makeBox(const Vec3& lo, const Vec3& hi) {
  if (!((hi - lo).array() > 0.0).all()) throw Error("box: hi must exceed lo on every axis");
  Mesh m;
  // vertex i has x from bit 0, y from bit 1, z from bit 2
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
  // each face as a quad a b c d, counter-clockwise seen from outside
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({u32(q[0]), u32(q[1]), u32(q[2])});
    m.triangles.push_back({u32(q[0]), u32(q[2]), u32(q[3])});
  }
  return finish(std::move(m), "box");
}

Mesh makePlane(double half, double height, int n) {
  if (!(half > 0.0) || n < 1) throw Error("plane: half-size must be positive and n at least 1");
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.vertices.emplace_back(-half + 2.0 * half * i / n, -half + 2.0 * half * j / n, height);
  auto at = [n](int i, int j) { return u32(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return finish(std::move(m), "plane");
}

Mesh makeCylinder(double radius, double height, int segments) {
  if (!(radius > 0.0) || !(height > 0.0) || segments < 3)
    throw Error("cylinder: radius and height must be positive and segments at least 3");
  Mesh m;
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / segments;
      m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), k * height);
    }
  const uint32_t bottom = u32(2 * segments), top = bottom + 1;
  m.vertices.emplace_back(0.0, 0.0, 0.0);
  m.vertices.emplace_back(0.0, 0.0, height);
  for (int i = 0; i < segments; ++i) {
    const uint32_t a = u32(i), b = u32((i + 1) % segments), c = a + u32(segments), d = b + u32(segments);
    m.triangles.push_back({a, b, d});
    m.triangles.push_back({a, d, c});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({top, c, d});
  }
  return finish(std::move(m), "cylinder");
}

Mesh makeSphere(double radius, int rings, int segments) {
  if (!(radius > 0.0) || rings < 2 || segments < 3)
    throw Error("sphere: radius must be positive, rings at least 2 and segments at least 3");
  Mesh m;
  m.vertices.emplace_back(0.0, 0.0, -radius);  // south pole
  for (int r = 1; r < rings; ++r) {
    const double polar = std::numbers::pi * r / rings;
    const double z = -radius * std::cos(polar), s = radius * std::sin(polar);
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * std::numbers::pi * i / segments;
      m.vertices.emplace_back(s * std::cos(a), s * std::sin(a), z);
    }
  }
  const uint32_t north = u32(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, radius);
  auto at = [segments](int r, int i) { return u32(1 + (r - 1) * segments + (i % segments)); };
  for (int i = 0; i < segments; ++i) {
    m.triangles.push_back({0, at(1, i + 1), at(1, i)});
    m.triangles.push_back({north, at(rings - 1, i), at(rings - 1, i + 1)});
  }
  for (int r = 1; r + 1 < rings; ++r)
    for (int i = 0; i < segments; ++i) {
      m.triangles.push_back({at(r, i), at(r, i + 1), at(r + 1, i + 1)});
      m.triangles.push_back({at(r, i), at(r + 1, i + 1), at(r + 1, i)});
    }
  return finish(std::move(m), "sphere");
}

}  // namespace settle
