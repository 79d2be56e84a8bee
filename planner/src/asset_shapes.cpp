// The bundled assets' meshes: surfaces swept through a stack of rings and closed at two poles, so every shape is
// watertight by construction and oriented outward without relying on finalizeMesh to fix it.
#include "settle/asset_shapes.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "settle/error.h"
#include "settle/shapes.h"

namespace settle {
namespace {

using Ring = std::vector<Vec3>;

/// Appends the surface through `rings` (all the same size, each a closed loop; consecutive loops run the same way),
/// closed by a fan to `first` before the first ring and to `last` after the last. Outward is (loop direction) x
/// (direction from ring to ring), which for the shapes below is away from the solid.
void sweep(Mesh& m, const Vec3& first, const std::vector<Ring>& rings, const Vec3& last) {
  const uint32_t n = static_cast<uint32_t>(rings.front().size());
  const uint32_t p0 = static_cast<uint32_t>(m.vertices.size());
  m.vertices.push_back(first);
  const uint32_t base = p0 + 1;
  for (const Ring& r : rings) m.vertices.insert(m.vertices.end(), r.begin(), r.end());
  const uint32_t p1 = static_cast<uint32_t>(m.vertices.size());
  m.vertices.push_back(last);
  auto at = [&](size_t k, uint32_t j) { return base + static_cast<uint32_t>(k) * n + j % n; };
  for (uint32_t j = 0; j < n; ++j) m.triangles.push_back({p0, at(0, j + 1), at(0, j)});
  for (size_t k = 0; k + 1 < rings.size(); ++k)
    for (uint32_t j = 0; j < n; ++j) {
      m.triangles.push_back({at(k, j), at(k, j + 1), at(k + 1, j + 1)});
      m.triangles.push_back({at(k, j), at(k + 1, j + 1), at(k + 1, j)});
    }
  const size_t l = rings.size() - 1;
  for (uint32_t j = 0; j < n; ++j) m.triangles.push_back({at(l, j), at(l, j + 1), p1});
}

/// A circle of radius r at height z about the z axis, counter-clockwise seen from +z.
Ring circle(double r, double z, int segments) {
  Ring ring;
  for (int j = 0; j < segments; ++j) {
    const double a = 2.0 * std::numbers::pi * j / segments;
    ring.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return ring;
}

/// The rectangle [-hx, hx] x [-hy, hy] at height z, `n` points a side, counter-clockwise seen from +z.
Ring rectangle(double hx, double hy, double z, int n) {
  const Vec3 corners[4] = {{hx, -hy, z}, {hx, hy, z}, {-hx, hy, z}, {-hx, -hy, z}};
  Ring ring;
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < n; ++i) ring.push_back(corners[c] + (corners[(c + 1) % 4] - corners[c]) * (double(i) / n));
  return ring;
}

/// A tube of radius r along a path with unit tangents, capped at both ends.
void tube(Mesh& m, const std::vector<Vec3>& path, const std::vector<Vec3>& tangents, double r, int segments) {
  std::vector<Ring> rings;
  for (size_t i = 0; i < path.size(); ++i) {
    const Vec3& t = tangents[i];
    // the path lies in the y = 0 plane, so y is a frame axis everywhere (no twist)
    const Vec3 v = Vec3::UnitY();
    const Vec3 u = v.cross(t).normalized();  // (u, v, t) right-handed
    Ring ring;
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * std::numbers::pi * j / segments;
      ring.push_back(path[i] + r * (std::cos(a) * u + std::sin(a) * v));
    }
    rings.push_back(std::move(ring));
  }
  sweep(m, path.front(), rings, path.back());
}

void addBox(Mesh& m, const Vec3& lo, const Vec3& hi) {
  const Mesh box = makeBox(lo, hi);
  const uint32_t base = static_cast<uint32_t>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), box.vertices.begin(), box.vertices.end());
  for (const auto& t : box.triangles) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
}

Mesh finish(Mesh mesh, std::string name) {
  mesh.name = std::move(name);
  finalizeMesh(mesh);
  return mesh;
}

}  // namespace

Mesh makeMug(double radius, double height, double wall, bool handle, int segments) {
  if (!(radius > 0) || !(height > 0) || !(wall > 0) || !(wall < radius) || !(wall < height) || segments < 8)
    throw Error("mug: radius, height and wall must be positive, the wall thinner than radius and height, and at least "
                "8 segments");
  const double inner = radius - wall;
  Mesh m;
  // the profile: out along the bottom, up the outside, across the rim, down the inside, in along the floor
  std::vector<Ring> rings{circle(0.5 * radius, 0, segments), circle(radius, 0, segments)};
  for (int k = 1; k <= 4; ++k) rings.push_back(circle(radius, height * k / 4, segments));
  for (int k = 0; k <= 3; ++k) rings.push_back(circle(inner, height - (height - wall) * k / 4, segments));
  rings.push_back(circle(inner, wall, segments));
  rings.push_back(circle(0.5 * inner, wall, segments));
  sweep(m, Vec3(0, 0, 0), rings, Vec3(0, 0, wall));

  if (handle) {
    // a C-shaped tube in the y = 0 plane on the +x side; its straight ends start inside the wall
    const double a = 0.3 * height;         // radius of the bend
    const double zc = 0.55 * height;       // centre of the bend
    const double r = std::min(0.06 * height, 0.4 * a);  // tube radius
    const double x0 = radius - 0.5 * wall;  // the ends, half way into the wall
    const double x1 = radius + 0.3 * a;     // where the bend begins
    std::vector<Vec3> path{{x0, 0, zc + a}}, tangents{Vec3::UnitX()};
    const int bend = 16;
    for (int k = 0; k <= bend; ++k) {
      const double phi = std::numbers::pi * (0.5 - double(k) / bend);
      path.emplace_back(x1 + a * std::cos(phi), 0, zc + a * std::sin(phi));
      tangents.emplace_back(std::sin(phi), 0, -std::cos(phi));
    }
    path.emplace_back(x0, 0, zc - a);
    tangents.push_back(-Vec3::UnitX());
    tube(m, path, tangents, r, 16);
  }
  return finish(std::move(m), "mug");
}

Mesh makeBin(double width, double depth, double height, double wall) {
  if (!(width > 0) || !(depth > 0) || !(height > 0) || !(wall > 0) || !(2 * wall < width) || !(2 * wall < depth) ||
      !(wall < height))
    throw Error("bin: sizes must be positive and the walls leave an inside (2 wall < width, depth; wall < height)");
  const double hx = 0.5 * width, hy = 0.5 * depth;
  const int n = 4;  // points a side, so the big faces are not single slivers
  Mesh m;
  const std::vector<Ring> rings{rectangle(0.5 * hx, 0.5 * hy, 0, n),
                                rectangle(hx, hy, 0, n),
                                rectangle(hx, hy, height, n),
                                rectangle(hx - wall, hy - wall, height, n),
                                rectangle(hx - wall, hy - wall, wall, n),
                                rectangle(0.5 * (hx - wall), 0.5 * (hy - wall), wall, n)};
  sweep(m, Vec3(0, 0, 0), rings, Vec3(0, 0, wall));
  return finish(std::move(m), "bin");
}

Mesh makeShelf(double width, double depth, double height, double wall, int shelves) {
  if (!(width > 0) || !(depth > 0) || !(height > 0) || !(wall > 0) || shelves < 0 || !(2 * wall < width) ||
      !(wall < depth) || !((shelves + 2) * wall < height))
    throw Error("shelf: sizes must be positive and the boards fit inside");
  // closed boxes that overlap by half a board, so no gap and no two boxes share a vertex
  const double hx = 0.5 * width, hy = 0.5 * depth, o = 0.5 * wall;
  Mesh m;
  addBox(m, Vec3(-hx, -hy, 0), Vec3(hx, hy, wall));                   // bottom
  addBox(m, Vec3(-hx, -hy, height - wall), Vec3(hx, hy, height));     // top
  addBox(m, Vec3(-hx, -hy, wall - o), Vec3(-hx + wall, hy, height - wall + o));  // sides
  addBox(m, Vec3(hx - wall, -hy, wall - o), Vec3(hx, hy, height - wall + o));
  addBox(m, Vec3(-hx + wall - o, -hy, wall - o), Vec3(hx - wall + o, -hy + wall, height - wall + o));  // back
  const double gap = (height - (shelves + 2) * wall) / (shelves + 1);
  for (int s = 1; s <= shelves; ++s) {
    const double z = wall + s * gap + (s - 1) * wall;
    addBox(m, Vec3(-hx + wall - o, -hy + wall - o, z), Vec3(hx - wall + o, hy, z + wall));
  }
  return finish(std::move(m), "shelf");
}

}  // namespace settle
