#include "primitives.h"

#include <cmath>

namespace settle::render {

Mat3 frameFor(const Vec3& dir) {
  const Vec3 z = dir;
  const Vec3 helper = std::abs(z.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 x = helper.cross(z).normalized();
  Mat3 r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

Primitive unitSphere(int rings, int segments) {
  Primitive s;
  auto at = [&](int i, int j) {
    const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
    return Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const Vec3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      for (const Vec3& p : {a, b, c, a, c, d}) s.add(p, p);
    }
  return s;
}

Primitive unitRound(bool cone, int segments) {
  Primitive s;
  for (int j = 0; j < segments; ++j) {
    const double a0 = 2 * M_PI * j / segments, a1 = 2 * M_PI * (j + 1) / segments;
    const Vec3 r0(std::cos(a0), std::sin(a0), 0), r1(std::cos(a1), std::sin(a1), 0);
    const Vec3 n0 = cone ? Vec3((r0 + Vec3(0, 0, 1)).normalized()) : r0;
    const Vec3 n1 = cone ? Vec3((r1 + Vec3(0, 0, 1)).normalized()) : r1;
    const Vec3 top0 = cone ? Vec3(0, 0, 1) : Vec3(r0 + Vec3::UnitZ()), top1 = cone ? Vec3(0, 0, 1) : Vec3(r1 + Vec3::UnitZ());
    s.add(r0, n0); s.add(r1, n1); s.add(top1, n1);
    s.add(r0, n0); s.add(top1, n1); s.add(top0, n0);
    s.add(Vec3::Zero(), -Vec3::UnitZ()); s.add(r1, -Vec3::UnitZ()); s.add(r0, -Vec3::UnitZ());
  }
  return s;
}

}  // namespace settle::render
