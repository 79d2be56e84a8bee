#pragma once
// Plain 3-vectors for the host-and-device geometry: no Eigen, templated on the scalar (float or double).
#include <cmath>

#include "settle/geometry/hd.h"

namespace settle::geo {

template <class T>
struct V3 {
  T x, y, z;
  SETTLE_HD T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

template <class T> SETTLE_HD V3<T> operator+(V3<T> a, V3<T> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> SETTLE_HD V3<T> operator-(V3<T> a, V3<T> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> SETTLE_HD V3<T> operator-(V3<T> a) { return {-a.x, -a.y, -a.z}; }
template <class T> SETTLE_HD V3<T> operator*(T s, V3<T> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> SETTLE_HD V3<T> operator*(V3<T> a, T s) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> SETTLE_HD T dot(V3<T> a, V3<T> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> SETTLE_HD V3<T> cross(V3<T> a, V3<T> b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> SETTLE_HD T norm2(V3<T> a) { return dot(a, a); }
template <class T> SETTLE_HD T norm(V3<T> a) { return std::sqrt(dot(a, a)); }
template <class T> SETTLE_HD V3<T> normalized(V3<T> a) {
  T n = norm(a);
  return n > T(0) ? (T(1) / n) * a : a;
}
template <class T> SETTLE_HD T minT(T a, T b) { return a < b ? a : b; }
template <class T> SETTLE_HD T maxT(T a, T b) { return a > b ? a : b; }
template <class T> SETTLE_HD T absT(T a) { return a < T(0) ? -a : a; }

/// A rigid transform x -> R x + t, R row-major.
template <class T>
struct Rigid {
  T r[9];
  V3<T> t;
  SETTLE_HD V3<T> rotate(V3<T> v) const {
    return {r[0] * v.x + r[1] * v.y + r[2] * v.z, r[3] * v.x + r[4] * v.y + r[5] * v.z,
            r[6] * v.x + r[7] * v.y + r[8] * v.z};
  }
  SETTLE_HD V3<T> rotateInverse(V3<T> v) const {
    return {r[0] * v.x + r[3] * v.y + r[6] * v.z, r[1] * v.x + r[4] * v.y + r[7] * v.z,
            r[2] * v.x + r[5] * v.y + r[8] * v.z};
  }
  SETTLE_HD V3<T> apply(V3<T> p) const { return rotate(p) + t; }
  SETTLE_HD V3<T> applyInverse(V3<T> p) const { return rotateInverse(p - t); }
};

/// An axis-aligned box.
template <class T>
struct Box3 {
  V3<T> lo, hi;
};

template <class T>
SETTLE_HD void growBox(Box3<T>& b, V3<T> p) {
  b.lo = {minT(b.lo.x, p.x), minT(b.lo.y, p.y), minT(b.lo.z, p.z)};
  b.hi = {maxT(b.hi.x, p.x), maxT(b.hi.y, p.y), maxT(b.hi.z, p.z)};
}

template <class T>
SETTLE_HD void growBox(Box3<T>& b, const Box3<T>& o) {
  growBox(b, o.lo);
  growBox(b, o.hi);
}

template <class T>
SETTLE_HD Box3<T> inflated(Box3<T> b, T r) {
  return {{b.lo.x - r, b.lo.y - r, b.lo.z - r}, {b.hi.x + r, b.hi.y + r, b.hi.z + r}};
}

template <class T>
SETTLE_HD bool boxesOverlap(const Box3<T>& a, const Box3<double>& b) {
  return !(a.hi.x < T(b.lo.x) || a.lo.x > T(b.hi.x) || a.hi.y < T(b.lo.y) || a.lo.y > T(b.hi.y) ||
           a.hi.z < T(b.lo.z) || a.lo.z > T(b.hi.z));
}

template <class T>
SETTLE_HD bool boxHolds(const Box3<T>& b, V3<T> p) {
  return p.x >= b.lo.x && p.y >= b.lo.y && p.z >= b.lo.z && p.x <= b.hi.x && p.y <= b.hi.y && p.z <= b.hi.z;
}

/// Whether the box of segment [p, q] overlaps b.
template <class T>
SETTLE_HD bool segmentBoxOverlaps(V3<T> p, V3<T> q, const Box3<T>& b) {
  return !(maxT(p.x, q.x) < b.lo.x || minT(p.x, q.x) > b.hi.x || maxT(p.y, q.y) < b.lo.y ||
           minT(p.y, q.y) > b.hi.y || maxT(p.z, q.z) < b.lo.z || minT(p.z, q.z) > b.hi.z);
}

/// The corners of a box.
template <class T>
SETTLE_HD V3<T> boxCorner(const Box3<T>& b, int i) {
  return {(i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z};
}

}  // namespace settle::geo
