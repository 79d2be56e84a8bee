#pragma once
// Unit primitives for the instanced markers (spheres, arrow shafts and heads), as position + normal arrays.
#include <vector>

#include "settle/types.h"

namespace settle::render {

struct Primitive {
  std::vector<float> positions, normals;  // 3 floats per vertex, unindexed triangles
  void add(const Vec3& p, const Vec3& n) {
    positions.insert(positions.end(), {float(p.x()), float(p.y()), float(p.z())});
    normals.insert(normals.end(), {float(n.x()), float(n.y()), float(n.z())});
  }
};

/// A rotation taking +Z to unit `dir`.
Mat3 frameFor(const Vec3& dir);
/// Radius 1 about the origin.
Primitive unitSphere(int rings = 12, int segments = 20);
/// Radius 1 from z = 0 to z = 1 (cone: apex at z = 1), closed at the bottom.
Primitive unitRound(bool cone, int segments = 20);

}  // namespace settle::render
