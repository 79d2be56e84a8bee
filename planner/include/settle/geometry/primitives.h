#pragma once
// Feature-pair primitives of the base algorithms, for one pair each: a vertex against a triangle and an edge against
// an edge, under a translation or a rotation, plus the distances the contact computation needs.
//
// Conventions: everything is in one frame (the caller maps the moving features into the fixed mesh's frame, or the
// other way for face-vertex pairs). Face normals are unit and outward. `tol` is the contact tolerance (a length).
// A pair already within tol at the start stops the motion (returns 0) only when the motion drives it inward; one the
// motion separates, or that does not move, does not stop it. Return value: the distance or angle, or a negative
// number for no contact in [0, limit].
#include "settle/geometry/trig_roots.h"

namespace settle::geo {

template <class T>
struct Tri {
  V3<T> a, b, c, n;  // corners and unit outward normal
};

/// A feature edge: its ends, the outward direction of the surface along it (sum of its faces' normals, unit), and the
/// normals of its two faces, which bound the directions it can touch along (an open edge has n2 = -n1: either side).
template <class T>
struct EdgeSeg {
  V3<T> p, q, n;
  V3<T> n1{}, n2{};
};

/// Whether an edge whose ends move with velocities vp and vq can lead into a contact: some normal of its cone must
/// face the motion somewhere along it (velocities are linear along the edge for translations and rotations alike).
template <class T>
SETTLE_HD bool edgeCanLead(const EdgeSeg<T>& e, V3<T> vp, V3<T> vq) {
  return dot(vp, e.n1) > T(0) || dot(vq, e.n1) > T(0) || dot(vp, e.n2) > T(0) || dot(vq, e.n2) > T(0);
}

/// True when q (on or near the triangle's plane) lies inside the triangle or within tol of its edges.
/// Also within tol of the triangle's box: at a sharp corner the edge margins alone reach up to tol / sin(angle / 2)
/// from it, beyond the tol-inflated boxes the kd-trees hold it in, so the search would miss what brute force accepts.
/// The box gets a relative 1e-9 more, so that a point computed on an axis-aligned face is not lost to rounding when
/// tol is 0 (initial_poses casts rays so).
template <class T>
SETTLE_HD bool insideTriangle(const Tri<T>& t, V3<T> q, T tol) {
  for (int k = 0; k < 3; ++k) {
    const T v = q[k], lo = minT(minT(t.a[k], t.b[k]), t.c[k]), hi = maxT(maxT(t.a[k], t.b[k]), t.c[k]);
    const T slack = tol + T(1e-9) * (absT(v) + (hi - lo));
    if (v < lo - slack || v > hi + slack) return false;
  }
  const V3<T> e0 = t.b - t.a, e1 = t.c - t.b, e2 = t.a - t.c;
  // Signed distance from each edge line, positive inside.
  const T d0 = dot(cross(e0, q - t.a), t.n), d1 = dot(cross(e1, q - t.b), t.n), d2 = dot(cross(e2, q - t.c), t.n);
  return d0 >= -tol * norm(e0) && d1 >= -tol * norm(e1) && d2 >= -tol * norm(e2);
}

/// The box that the box of a triangle no wider than `extent` (along each axis) must meet to hold a point that
/// insideTriangle(t, q, tol) accepts, for q within tol of a point of box b: b grown by that test's slack, with the
/// triangle's width bounded by extent, and by tol more. Computed once for many triangles, each then one box test: a
/// cheap pass before a vertex's test against t.
template <class T>
SETTLE_HD Box3<T> triangleReach(const Box3<T>& b, T tol, V3<T> extent) {
  auto grow = [&](T lo, T hi, T width) { return T(2) * tol + T(1e-9) * (maxT(absT(lo), absT(hi)) + tol + width); };
  const V3<T> g{grow(b.lo.x, b.hi.x, extent.x), grow(b.lo.y, b.hi.y, extent.y), grow(b.lo.z, b.hi.z, extent.z)};
  return {b.lo - g, b.hi + g};
}

// ---- translation -----------------------------------------------------------------------------------------------

/// Vertex p moving along unit d against triangle t: the distance s in [0, limit] at which it meets the triangle.
template <class T>
SETTLE_HD T translateVertexTriangle(V3<T> p, V3<T> d, const Tri<T>& t, T tol, T limit) {
  const T h = dot(t.n, p - t.a);
  const T vn = dot(d, t.n);
  if (absT(h) <= tol && insideTriangle(t, p - h * t.n, tol)) return vn < T(0) ? T(0) : T(-1);
  if (vn == T(0)) return T(-1);
  const T s = -h / vn;
  if (!(s > T(0)) || s > limit) return T(-1);
  return insideTriangle(t, p + s * d, tol) ? s : T(-1);
}

/// Line parameters (u on e1 from p0, w on e2 from q0) where two lines cross, given n = e1 x e2 (non-zero).
template <class T>
SETTLE_HD void lineCrossing(V3<T> p0, V3<T> e1, V3<T> q0, V3<T> e2, V3<T> n, T& u, T& w) {
  const V3<T> r = p0 - q0;
  const T nn = norm2(n);
  u = -dot(r, cross(e2, n)) / nn;
  w = -dot(r, cross(e1, n)) / nn;
}

/// The unit normal of two crossing edges, oriented from the fixed surface toward the moving one.
template <class T>
SETTLE_HD V3<T> edgeContactNormal(V3<T> n, const EdgeSeg<T>& moving, const EdgeSeg<T>& fixed, T gap) {
  const V3<T> m = normalized(n);
  const T side = dot(m, fixed.n - moving.n);
  if (side != T(0)) return side > T(0) ? m : -m;
  return gap >= T(0) ? m : -m;
}

/// Parameter margin: the crossing must lie on both segments, within tol of their ends.
template <class T>
SETTLE_HD bool onBothSegments(T u, T w, T tol_u, T tol_w) {
  return u >= -tol_u && u <= T(1) + tol_u && w >= -tol_w && w <= T(1) + tol_w;
}

/// Moving edge a (translating along unit d) against fixed edge b.
template <class T>
SETTLE_HD T translateEdgeEdge(const EdgeSeg<T>& a, V3<T> d, const EdgeSeg<T>& b, T tol, T limit) {
  const V3<T> e1 = a.q - a.p, e2 = b.q - b.p;
  const V3<T> n = cross(e1, e2);
  const T nl = norm(n), l1 = norm(e1), l2 = norm(e2);
  if (!(nl > T(1e-12) * l1 * l2)) return T(-1);  // parallel: the vertex-face pairs cover it
  const V3<T> m = (T(1) / nl) * n;
  const T gap = dot(a.p - b.p, m);
  const T tu = tol / l1, tw = tol / l2;
  T u, w;
  if (absT(gap) <= tol) {
    lineCrossing(a.p, e1, b.p, e2, n, u, w);
    if (onBothSegments(u, w, tu, tw)) {
      const V3<T> cn = edgeContactNormal(n, a, b, gap);
      return dot(d, cn) < T(0) ? T(0) : T(-1);
    }
  }
  const T dm = dot(d, m);
  if (dm == T(0)) return T(-1);
  const T s = -gap / dm;
  if (!(s > T(0)) || s > limit) return T(-1);
  lineCrossing(a.p + s * d, e1, b.p, e2, n, u, w);
  return onBothSegments(u, w, tu, tw) ? s : T(-1);
}

// ---- rotation --------------------------------------------------------------------------------------------------

/// A rotation about the line through c along unit a; a point p moves on c + par + cos(t) perp + sin(t) (a x perp).
template <class T>
struct Circle {
  V3<T> center, u, w;  // center on the axis, radius vectors at t = 0 and t = pi/2
  SETTLE_HD V3<T> at(T t) const { return center + std::cos(t) * u + std::sin(t) * w; }
};

template <class T>
SETTLE_HD Circle<T> circleOf(V3<T> p, V3<T> c, V3<T> a) {
  const V3<T> r = p - c;
  const V3<T> par = dot(r, a) * a;
  const V3<T> perp = r - par;
  return {c + par, perp, cross(a, perp)};
}

/// Whether the direction (c, s) (a unit cos/sin pair) may lie in the sector [0, angle] whose end is (ce, se): a
/// cheap pass before a crossing's inside test, within a slack that only widens it. angle >= 2 pi: every direction.
template <class T>
SETTLE_HD bool inSector(T c, T s, T ce, T se, T angle) {
  if (angle >= T(2) * kPi<T>()) return true;
  const T slack = T(1e-9);
  const bool after_start = s >= -slack, before_end = c * se - s * ce >= -slack;
  return angle > kPi<T>() ? (after_start || before_end) : (after_start && before_end);
}

/// Vertex p on circle k (k = circleOf(p, c, a), rho2 = |k.u|^2) against triangle t: the angle in [0, limit] at which
/// it meets the triangle. The circle's crossings of the plane are found as cos/sin pairs, without trigonometry; the
/// angle (one atan2) is computed only for a crossing inside the triangle, and the inside test only for one in the
/// sector [0, sector] (sector >= limit, given with its cos and sin; the default, a whole turn, passes every crossing).
template <class T>
SETTLE_HD T rotateCircleTriangle(const Circle<T>& k, T rho2, V3<T> p, const Tri<T>& t, T tol, T limit,
                                 T sector_cos = T(1), T sector_sin = T(0), T sector = T(2) * kPi<T>()) {
  if (!(rho2 > tol * tol)) return T(-1);  // on the axis: it does not move
  // Height above the plane along the circle: k0 + k1 cos t + k2 sin t.
  const T k0 = dot(t.n, k.center - t.a), k1 = dot(t.n, k.u), k2 = dot(t.n, k.w);
  const T h = k0 + k1;
  const T rr = k1 * k1 + k2 * k2;
  T skip = T(-1);
  if (absT(h) <= tol) {
    if (insideTriangle(t, p - h * t.n, tol)) {
      if (k2 < T(0) || (k2 == T(0) && k1 > T(0))) return T(0);
      skip = T(2) * tol / std::sqrt(rho2);  // the root at the contact it leaves
    }
  } else if (k0 * k0 > rr) {
    return T(-1);  // the circle never reaches the plane
  }
  const T r = std::sqrt(rr);
  if (!(r > T(0))) return T(-1);
  const T cs = -k0 / r;  // cos of the crossings' angles from the phase (k1, k2) / r
  if (cs > T(1) || cs < T(-1)) return T(-1);
  const T sn = std::sqrt(maxT(T(0), T(1) - cs * cs));
  const T cp = k1 / r, sp = k2 / r;
  T found = T(-1);
  for (int i = 0; i < 2; ++i) {
    const T sg = i == 0 ? T(-1) : T(1);  // phase - alpha, phase + alpha
    const T ct = cs * cp - sg * sn * sp, st = cs * sp + sg * sn * cp;
    if (!inSector(ct, st, sector_cos, sector_sin, sector)) continue;
    if (!insideTriangle(t, k.center + ct * k.u + st * k.w, tol)) continue;
    T ang = std::atan2(st, ct);
    if (ang < T(0)) ang += T(2) * kPi<T>();
    if (ang > limit || ang <= skip || ang == T(0)) continue;
    if (found < T(0) || ang < found) found = ang;
    if (sn == T(0)) break;  // a touch: one crossing
  }
  return found;
}

/// Vertex p rotating about (c, a) against triangle t: the angle in [0, limit] at which it meets the triangle.
template <class T>
SETTLE_HD T rotateVertexTriangle(V3<T> p, V3<T> c, V3<T> a, const Tri<T>& t, T tol, T limit) {
  const Circle<T> k = circleOf(p, c, a);
  return rotateCircleTriangle(k, norm2(k.u), p, t, tol, limit);
}

/// Moving edge e rotating about (c, a) against fixed edge f: the angle in [0, limit] at which they cross.
template <class T>
SETTLE_HD T rotateEdgeEdge(const EdgeSeg<T>& e, V3<T> c, V3<T> a, const EdgeSeg<T>& f, T tol, T limit) {
  const Circle<T> k0 = circleOf(e.p, c, a);
  const V3<T> e1 = e.q - e.p, e2 = f.q - f.p;
  const T l1 = norm(e1), l2 = norm(e2);
  const T tu = tol / l1, tw = tol / l2;
  // e1(t) = ce + cos t ue + sin t we
  const V3<T> ce = dot(e1, a) * a, ue = e1 - ce, we = cross(a, ue);
  T skip = T(-1);
  {
    const V3<T> n = cross(e1, e2);
    const T nl = norm(n);
    if (nl > T(1e-12) * l1 * l2) {
      const T gap = dot(e.p - f.p, n) / nl;
      T u, w;
      lineCrossing(e.p, e1, f.p, e2, n, u, w);
      if (absT(gap) <= tol && onBothSegments(u, w, tu, tw)) {
        const V3<T> x = e.p + u * e1;
        const V3<T> v = cross(a, x - c);
        const T speed = norm(v);
        if (!(speed > tol)) return T(-1);  // the crossing sits on the axis: this pair cannot stop the turn
        if (dot(v, edgeContactNormal(n, e, f, gap)) < T(0)) return T(0);
        skip = T(2) * tol / speed;
      }
    }
  }
  // g(t) = (p(t) - q0) . (e1(t) x e2): zero where the rotating edge's line meets the fixed edge's line.
  const V3<T> d0 = k0.center - f.p, d1 = k0.u, d2 = k0.w;
  const V3<T> n0 = cross(ce, e2), n1 = cross(ue, e2), n2 = cross(we, e2);
  Trig2<T> g;
  g.a0 = dot(d0, n0) + T(0.5) * (dot(d1, n1) + dot(d2, n2));
  g.a1 = dot(d0, n1) + dot(d1, n0);
  g.b1 = dot(d0, n2) + dot(d2, n0);
  g.a2 = T(0.5) * (dot(d1, n1) - dot(d2, n2));
  g.b2 = T(0.5) * (dot(d1, n2) + dot(d2, n1));
  T roots[16];
  const int n = trig2Roots(g, T(0), limit, roots, 16);
  for (int i = 0; i < n; ++i) {
    const T ang = roots[i];
    if (ang <= skip || ang == T(0)) continue;
    const T ca = std::cos(ang), sa = std::sin(ang);
    const V3<T> p = k0.center + ca * k0.u + sa * k0.w;
    const V3<T> et = ce + ca * ue + sa * we;
    const V3<T> nt = cross(et, e2);
    if (!(norm(nt) > T(1e-12) * l1 * l2)) continue;
    T u, w;
    lineCrossing(p, et, f.p, e2, nt, u, w);
    if (onBothSegments(u, w, tu, tw)) return ang;
  }
  return T(-1);
}

// ---- distances for the contact computation ---------------------------------------------------------------------

/// The point of triangle t closest to p (Ericson, Real-Time Collision Detection 5.1.5).
template <class T>
SETTLE_HD V3<T> closestOnTriangle(V3<T> p, const Tri<T>& t) {
  const V3<T> ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
  const T d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= T(0) && d2 <= T(0)) return t.a;
  const V3<T> bp = p - t.b;
  const T d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= T(0) && d4 <= d3) return t.b;
  const T vc = d1 * d4 - d3 * d2;
  if (vc <= T(0) && d1 >= T(0) && d3 <= T(0)) return t.a + (d1 / (d1 - d3)) * ab;
  const V3<T> cp = p - t.c;
  const T d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= T(0) && d5 <= d6) return t.c;
  const T vb = d5 * d2 - d1 * d6;
  if (vb <= T(0) && d2 >= T(0) && d6 <= T(0)) return t.a + (d2 / (d2 - d6)) * ac;
  const T va = d3 * d6 - d5 * d4;
  if (va <= T(0) && (d4 - d3) >= T(0) && (d5 - d6) >= T(0))
    return t.b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (t.c - t.b);
  const T denom = T(1) / (va + vb + vc);
  return t.a + (vb * denom) * ab + (vc * denom) * ac;
}

/// Closest points of two segments: parameters s on [p1,q1] and t on [p2,q2] (Ericson 5.1.9).
template <class T>
SETTLE_HD void closestSegmentSegment(V3<T> p1, V3<T> q1, V3<T> p2, V3<T> q2, T& s, T& t) {
  const V3<T> d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const T a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const T c = dot(d1, r), b = dot(d1, d2);
  const T denom = a * e - b * b;
  s = denom > T(0) ? minT(maxT((b * f - c * e) / denom, T(0)), T(1)) : T(0);
  t = (b * s + f) / e;
  if (t < T(0)) {
    t = T(0);
    s = minT(maxT(-c / a, T(0)), T(1));
  } else if (t > T(1)) {
    t = T(1);
    s = minT(maxT((b - c) / a, T(0)), T(1));
  }
}

}  // namespace settle::geo
