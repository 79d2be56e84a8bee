#pragma once
// Exact roots of the trigonometric equations the rotation computation reduces to.
//   degree 1: k0 + k1 cos t + k2 sin t = 0                       (a vertex circle meets a plane), closed form
//   degree 2: a0 + a1 cos t + b1 sin t + a2 cos 2t + b2 sin 2t = 0 (a rotating edge meets a fixed edge's line)
// Degree 2 is solved on chunks of at most pi/2 with t = tan(tau/2) in [0, 1], a quartic whose real roots are isolated
// by the roots of its derivatives (monotone brackets, then safeguarded Newton): no stepping, no missed sign change.
#include <limits>

#include "settle/geometry/vec3.h"

namespace settle::geo {

template <class T> SETTLE_HD T kPi() { return T(3.14159265358979323846); }

/// Wraps an angle into [0, 2 pi).
template <class T>
SETTLE_HD T wrapAngle(T a) {
  const T two_pi = T(2) * kPi<T>();
  if (a < T(0) || a >= two_pi) a -= two_pi * std::floor(a / two_pi);  // rarely more than one turn off
  if (a >= two_pi) a -= two_pi;
  if (a < T(0)) a = T(0);
  return a;
}

/// Roots of k0 + k1 cos t + k2 sin t in [0, 2 pi); returns how many (0..2), ascending.
template <class T>
SETTLE_HD int trig1Roots(T k0, T k1, T k2, T roots[2]) {
  const T r = std::sqrt(k1 * k1 + k2 * k2);
  if (!(r > T(0))) return 0;
  const T c = -k0 / r;
  if (c > T(1) || c < T(-1)) return 0;
  const T phi = std::atan2(k2, k1);
  const T alpha = std::acos(c);
  T t0 = wrapAngle(phi - alpha), t1 = wrapAngle(phi + alpha);
  if (t1 < t0) { T s = t0; t0 = t1; t1 = s; }
  roots[0] = t0;
  roots[1] = t1;
  return alpha == T(0) ? 1 : 2;
}

/// Evaluates c[0] + c[1] x + ... + c[n] x^n.
template <class T>
SETTLE_HD T polyEval(const T* c, int n, T x) {
  T v = c[n];
  for (int i = n - 1; i >= 0; --i) v = v * x + c[i];
  return v;
}

/// The root of a polynomial in [lo, hi] where it changes sign and is monotone: safeguarded Newton.
template <class T>
SETTLE_HD T polyBracketRoot(const T* c, const T* dc, int n, T lo, T hi, T flo) {
  T x = T(0.5) * (lo + hi);
  for (int it = 0; it < 100; ++it) {
    const T fx = polyEval(c, n, x);
    if (fx == T(0)) return x;
    if ((fx < T(0)) == (flo < T(0))) lo = x; else hi = x;
    const T d = polyEval(dc, n - 1, x);
    T nx = d != T(0) ? x - fx / d : T(0.5) * (lo + hi);
    if (!(nx > lo && nx < hi)) nx = T(0.5) * (lo + hi);
    if (nx == x || hi - lo <= T(4) * std::numeric_limits<T>::epsilon() * maxT(T(1), absT(x))) return nx;
    x = nx;
  }
  return x;
}

/// Real roots in [lo, hi] of c[0] + ... + c[n] x^n, n <= 4, ascending; returns how many (at most n).
/// A root of even multiplicity (a touch without a sign change) is reported only where the value is exactly zero.
template <class T>
SETTLE_HD int polyRoots(const T* c, int n, T lo, T hi, T* roots) {
  while (n > 0 && c[n] == T(0)) --n;
  if (n == 0) return 0;
  if (n == 1) {
    const T x = -c[0] / c[1];
    if (x >= lo && x <= hi) { roots[0] = x; return 1; }
    return 0;
  }
  T dc[4] = {};
  for (int i = 1; i <= n; ++i) dc[i - 1] = T(i) * c[i];
  T crit[4];
  const int nc = polyRoots(dc, n - 1, lo, hi, crit);
  // Brackets between consecutive critical points are monotone.
  T pts[6];
  int np = 0;
  pts[np++] = lo;
  for (int i = 0; i < nc; ++i) if (crit[i] > lo && crit[i] < hi) pts[np++] = crit[i];
  pts[np++] = hi;
  int count = 0;
  T fa = polyEval(c, n, pts[0]);
  if (fa == T(0)) roots[count++] = pts[0];
  for (int i = 0; i + 1 < np; ++i) {
    const T a = pts[i], b = pts[i + 1];
    const T fb = polyEval(c, n, b);
    if (fb == T(0)) {
      if (count == 0 || roots[count - 1] != b) roots[count++] = b;
    } else if (fa != T(0) && (fa < T(0)) != (fb < T(0))) {
      roots[count++] = polyBracketRoot(c, dc, n, a, b, fa);
    }
    fa = fb;
    if (count >= n) break;
  }
  return count;
}

/// Coefficients of a0 + a1 cos t + b1 sin t + a2 cos 2t + b2 sin 2t.
template <class T>
struct Trig2 {
  T a0, a1, b1, a2, b2;
  SETTLE_HD T operator()(T t) const {
    return a0 + a1 * std::cos(t) + b1 * std::sin(t) + a2 * std::cos(T(2) * t) + b2 * std::sin(T(2) * t);
  }
};

/// Roots of a degree-2 trigonometric polynomial in [lo, hi] (0 <= lo <= hi <= 2 pi), ascending; at most 4 per
/// chunk of pi/2, `cap` in all. Returns how many.
template <class T>
SETTLE_HD int trig2Roots(const Trig2<T>& f, T lo, T hi, T* roots, int cap) {
  // the constant outweighs every other term: never zero, whatever t (most edge pairs that reach the quartic)
  if (absT(f.a0) > absT(f.a1) + absT(f.b1) + absT(f.a2) + absT(f.b2)) return 0;
  const T chunk = T(0.5) * kPi<T>();
  int count = 0;
  for (T start = lo; start < hi && count < cap; start += chunk) {
    const T len = minT(chunk, hi - start);
    // f(start + tau) with the coefficients turned by start and 2 start.
    const T c1 = std::cos(start), s1 = std::sin(start), c2 = std::cos(T(2) * start), s2 = std::sin(T(2) * start);
    const T a1 = f.a1 * c1 + f.b1 * s1, b1 = f.b1 * c1 - f.a1 * s1;
    const T a2 = f.a2 * c2 + f.b2 * s2, b2 = f.b2 * c2 - f.a2 * s2;
    const T q[5] = {f.a0 + a1 + a2, T(2) * b1 + T(4) * b2, T(2) * f.a0 - T(6) * a2, T(2) * b1 - T(4) * b2,
                    f.a0 - a1 + a2};
    const T x_hi = std::tan(T(0.5) * len);
    // On [0, x_hi] the quartic moves from q(0) by at most sum |q_i| x_hi^i: a constant beyond that leaves no root in
    // the chunk, and the isolation below (derivatives' roots, Newton) is spared: 43% of the chunks of W0's edge pairs.
    const T reach = x_hi * (absT(q[1]) + x_hi * (absT(q[2]) + x_hi * (absT(q[3]) + x_hi * absT(q[4]))));
    if (absT(q[0]) > reach) continue;
    T ts[4];
    const int n = polyRoots(q, 4, T(0), x_hi, ts);
    for (int i = 0; i < n && count < cap; ++i) {
      const T t = start + T(2) * std::atan(ts[i]);
      if (count > 0 && t <= roots[count - 1]) continue;  // a chunk boundary found twice
      roots[count++] = minT(t, hi);
    }
  }
  return count;
}

}  // namespace settle::geo
