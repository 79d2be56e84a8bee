#pragma once
// Bounds in cylindrical coordinates about a rotation axis: height along it and distance from it. A rotation keeps
// every point's height and distance, so two sets that never share one cannot meet while turning, whatever the angle:
// culls of the rotation search (queries.h), for single edges and for whole clusters. And a fast arctangent.
#include "settle/geometry/vec3.h"
#include "settle/geometry/trig_roots.h"

namespace settle::geo {

/// The heights along a rotation axis and the distances from it that a segment covers; a rotation keeps both.
struct CylinderSpan {
  double h_lo, h_hi, r_lo, r_hi;
  SETTLE_HD bool overlaps(const CylinderSpan& o, double tol) const {
    return h_lo <= o.h_hi + tol && o.h_lo <= h_hi + tol && r_lo <= o.r_hi + tol && o.r_lo <= r_hi + tol;
  }
};

SETTLE_HD CylinderSpan cylinderSpan(V3<double> p, V3<double> q, V3<double> c, V3<double> a) {
  const double hp = dot(p - c, a), hq = dot(q - c, a);
  const V3<double> rp = (p - c) - hp * a, rq = (q - c) - hq * a;
  // The radius is convex along the segment: its minimum is at the closest point of the radial part to the axis.
  const V3<double> dr = rq - rp;
  const double dd = norm2(dr);
  const double t = dd > 0.0 ? minT(maxT(-dot(rp, dr) / dd, 0.0), 1.0) : 0.0;
  const double np = norm(rp), nq = norm(rq);
  return {minT(hp, hq), maxT(hp, hq), norm(rp + t * dr), maxT(np, nq)};
}

/// Whether segment [p, q] shares a height and a distance with span s (within tol), as cylinderSpan(p, q, c, a)
/// .overlaps(s, tol) says, but heights first and the distances squared: most segments fail on the heights, and
/// none needs a square root.
SETTLE_HD bool spanReaches(const CylinderSpan& s, V3<double> p, V3<double> q, V3<double> c, V3<double> a,
                           double tol) {
  const double hp = dot(p - c, a), hq = dot(q - c, a);
  if (minT(hp, hq) > s.h_hi + tol || maxT(hp, hq) < s.h_lo - tol) return false;
  const V3<double> rp = (p - c) - hp * a, rq = (q - c) - hq * a;
  const V3<double> dr = rq - rp;
  const double dd = norm2(dr);
  const double t = dd > 0.0 ? minT(maxT(-dot(rp, dr) / dd, 0.0), 1.0) : 0.0;
  const double near = s.r_hi + tol, far = s.r_lo - tol;  // the segment's least distance <= near, its most >= far
  if (norm2(rp + t * dr) > near * near) return false;
  return far <= 0.0 || maxT(norm2(rp), norm2(rq)) >= far * far;
}

/// The support of a box of half-extents e along u: sum |u_k| e_k.
SETTLE_HD double absDot(V3<double> u, V3<double> e) { return absT(u.x) * e.x + absT(u.y) * e.y + absT(u.z) * e.z; }

/// The heights along the axis (c, a) and the distances from it that box b covers, grown by pad on every side: its
/// supports along the axis, along the radial direction of its centre and along the tangent there.
SETTLE_HD CylinderSpan boxSpan(V3<double> c, V3<double> a, const Box3<double>& b, double pad) {
  const V3<double> ext = 0.5 * (b.hi - b.lo) + V3<double>{pad, pad, pad};
  const V3<double> d = 0.5 * (b.lo + b.hi) - c;
  const double h = dot(d, a), sh = absDot(a, ext);
  const V3<double> radial = d - h * a;
  const double r = norm(radial);
  if (!(r > 0.0)) return {h - sh, h + sh, 0.0, norm(ext)};
  const V3<double> u = (1.0 / r) * radial;
  const double sr = absDot(u, ext), st = absDot(cross(a, u), ext);
  return {h - sh, h + sh, maxT(0.0, r - sr), std::sqrt((r + sr) * (r + sr) + st * st)};
}

/// atan on [0, 1] to 2e-8 (Abramowitz & Stegun 4.4.49): the bounds need angles often and only to a known error,
/// which kAngleSlack covers; libm's atan2 was a fifth of the rotation time.
SETTLE_HD double atanUnit(double x) {
  const double z = x * x;
  return x * (1.0 + z * (-0.3333314528 + z * (0.1999355085 + z * (-0.1420889944 + z * (0.1065626393 +
             z * (-0.0752896400 + z * (0.0429096138 + z * (-0.0161657367 + z * 0.0028662257))))))));
}
/// Error bound of atanFast / atan2Fast, with room for rounding (the unit test checks it).
constexpr double kAngleSlack = 1e-7;

/// atan2 within kAngleSlack, in (-pi, pi]; 0 at the origin.
SETTLE_HD double atan2Fast(double y, double x) {
  const double ax = absT(x), ay = absT(y);
  const double big = maxT(ax, ay);
  if (!(big > 0.0)) return 0.0;
  double t = atanUnit(minT(ax, ay) / big);
  if (ay > ax) t = 0.5 * kPi<double>() - t;
  if (x < 0.0) t = kPi<double>() - t;
  return y < 0.0 ? -t : t;
}

}  // namespace settle::geo
