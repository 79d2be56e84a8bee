#pragma once
// Bounds in cylindrical coordinates about a rotation axis: height along it, distance from it, and angle about it.
// A rotation keeps every point's height and distance, so two sets that never share one cannot meet while turning,
// whatever the angle; the angles bound how far one set must turn before it can reach the other. These are the culls
// of the rotation search (rotate_dual.h), for a whole kd-tree node at once and for single features.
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

/// A rotation axis seen from two frames: the frame it is given in (the static mesh's, "target") and the frame of the
/// boxes that are carried into it by `to_target` ("source"). e1, e2 = a x e1 complete a right-handed frame, so that
/// angles grow in the sense of the turn (Circle::at).
struct CylFrame {
  V3<double> c, a, e1, e2;        // target frame
  V3<double> a_s, e1_s, e2_s;     // the same directions in the source frame
  Rigid<double> to_target;
};

/// A frame whose source is the target itself (to_target is the identity).
SETTLE_HD CylFrame cylFrame(V3<double> c, V3<double> a, const Rigid<double>& to_target) {
  // e1: any unit vector normal to a, from the coordinate axis least aligned with it.
  const double ax = absT(a.x), ay = absT(a.y), az = absT(a.z);
  const V3<double> pick =
      ax <= ay && ax <= az ? V3<double>{1, 0, 0} : (ay <= az ? V3<double>{0, 1, 0} : V3<double>{0, 0, 1});
  const V3<double> e1 = normalized(pick - dot(pick, a) * a);
  const V3<double> e2 = cross(a, e1);
  return {c, a, e1, e2, to_target.rotateInverse(a), to_target.rotateInverse(e1), to_target.rotateInverse(e2),
          to_target};
}

/// A set of points in cylindrical coordinates: heights [h_lo, h_hi], distances [r_lo, r_hi], angles within `half` of
/// `theta` (half >= pi: any angle).
struct CylBound {
  double h_lo, h_hi, r_lo, r_hi, theta, half;
};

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

/// Turns an angular half-width into a bound: the slack added, anything from pi on meaning every angle.
SETTLE_HD double widen(double half) { return half + kAngleSlack; }

/// The bound of box b (in the source frame when `moved`, else in the target frame), grown by pad on every side.
/// The box's supports along the axis, the radial direction of its centre and the tangent there bound its heights and
/// distances; its angles lie within atan(tangential / nearest radial) of the centre's when it keeps off the axis.
SETTLE_HD CylBound cylBoundOfBox(const CylFrame& f, const Box3<double>& b, double pad, bool moved) {
  const V3<double> mid = 0.5 * (b.lo + b.hi);
  const V3<double> ext = 0.5 * (b.hi - b.lo) + V3<double>{pad, pad, pad};
  const V3<double> d = (moved ? f.to_target.apply(mid) : mid) - f.c;
  const V3<double> as = moved ? f.a_s : f.a, e1s = moved ? f.e1_s : f.e1, e2s = moved ? f.e2_s : f.e2;
  const double h = dot(d, f.a), x = dot(d, f.e1), y = dot(d, f.e2);
  const double sh = absDot(as, ext);
  const double r = std::sqrt(x * x + y * y);
  CylBound out{h - sh, h + sh, 0.0, 0.0, 0.0, 4.0};
  if (r > 0.0) {
    const double ir = 1.0 / r;
    const double sr = absDot(ir * (x * e1s + y * e2s), ext);  // support along the radial direction
    const double st = absDot(ir * (x * e2s - y * e1s), ext);  // and along the tangent a x radial
    out.r_lo = maxT(0.0, r - sr);
    out.r_hi = std::sqrt((r + sr) * (r + sr) + st * st);
    const double near = r - sr;
    if (near > 0.0) {
      out.theta = atan2Fast(y, x);
      out.half = widen(st <= near ? atanUnit(st / near) : 0.5 * kPi<double>() - atanUnit(near / st));
    }
  } else {
    out.r_hi = norm(ext);
  }
  return out;
}

/// The bound of a single point (target frame): exact heights and distance, its angle to the slack.
SETTLE_HD CylBound cylBoundOfPoint(const CylFrame& f, V3<double> p) {
  const V3<double> d = p - f.c;
  const double h = dot(d, f.a), x = dot(d, f.e1), y = dot(d, f.e2);
  const double r = std::sqrt(x * x + y * y);
  return {h, h, r, r, atan2Fast(y, x), r > 0.0 ? kAngleSlack : 4.0};
}

/// Whether the heights and distances of two bounds overlap: a necessary condition for them to meet while turning.
SETTLE_HD bool cylOverlap(const CylBound& p, const CylBound& q) {
  return p.h_lo <= q.h_hi && q.h_lo <= p.h_hi && p.r_lo <= q.r_hi && q.r_lo <= p.r_hi;
}

/// The least angle in [0, 2 pi) that the turning set p must turn before its angles meet those of the static set q.
SETTLE_HD double cylLeastTurn(const CylBound& p, const CylBound& q) {
  const double pi = kPi<double>();
  const double reach = p.half + q.half;
  if (reach >= pi) return 0.0;
  double delta = q.theta - p.theta;  // in (-2 pi, 2 pi)
  if (delta > pi) delta -= 2.0 * pi;
  if (delta < -pi) delta += 2.0 * pi;
  if (absT(delta) <= reach) return 0.0;
  const double t = delta - reach;  // in (-2 pi, pi)
  return t < 0.0 ? t + 2.0 * pi : t;
}

}  // namespace settle::geo
