#pragma once
// The box of a circular arc: the cheap bound that the rotation search tests split planes and swept features against
// before any trigonometry.
#include "settle/geometry/primitives.h"

namespace settle::geo {

/// The angles [from, limit] of an arc, with the cosines and sines of its start and of its span: computed once for all
/// the arcs of a query that share them. from is 0 but where the rotation search goes a window of angles at a time.
struct ArcSpan {
  double from, limit;
  double cos_f, sin_f;  // of from
  double cos_d, sin_d;  // of limit - from
};
SETTLE_HD ArcSpan arcSpan(double from, double limit) {
  return {from, limit, std::cos(from), std::sin(from), std::cos(limit - from), std::sin(limit - from)};
}
SETTLE_HD ArcSpan arcSpan(double limit) { return arcSpan(0.0, limit); }

/// A box holding the points c.at(t), t in [end.from, end.limit]: the ends, and each coordinate's extreme (centre +-
/// its amplitude) where the direction of that extreme lies in the arc's sector. The circle is first turned to start at
/// end.from, so that the sector starts at 0; the sector tests are the signs of two cross products, no trigonometry,
/// and an amplitude's square root is taken only for an extreme inside the sector (for the short arcs of a window, few).
SETTLE_HD Box3<double> arcBox(const Circle<double>& c, const ArcSpan& end) {
  const V3<double> u = end.cos_f * c.u + end.sin_f * c.w, w = end.cos_f * c.w - end.sin_f * c.u;
  const V3<double> p0 = c.center + u, p1 = c.center + end.cos_d * u + end.sin_d * w;
  double lo[3] = {minT(p0.x, p1.x), minT(p0.y, p1.y), minT(p0.z, p1.z)};
  double hi[3] = {maxT(p0.x, p1.x), maxT(p0.y, p1.y), maxT(p0.z, p1.z)};
  const double span = end.limit - end.from;
  const bool whole = span >= 2.0 * kPi<double>(), wide = span > kPi<double>();
  for (int k = 0; k < 3; ++k) {
    // coordinate k is centre + u_k cos s + w_k sin s: largest where (cos s, sin s) points along (u_k, w_k), least
    // where it points against it. That direction is past the start when w_k >= 0 and before the end when
    // u_k sin(span) - w_k cos(span) >= 0 (within a slack, which only grows the box).
    const double x = u[k], y = w[k];
    const double slack = 1e-9 * (absT(x) + absT(y));
    const double e = x * end.sin_d - y * end.cos_d;
    const bool top = whole || (wide ? (y >= -slack || e >= -slack) : (y >= -slack && e >= -slack));
    const bool bottom = whole || (wide ? (y <= slack || e <= slack) : (y <= slack && e <= slack));
    if (!top && !bottom) continue;
    const double amp = std::sqrt(x * x + y * y);
    if (top) hi[k] = maxT(hi[k], c.center[k] + amp);
    if (bottom) lo[k] = minT(lo[k], c.center[k] - amp);
  }
  return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

SETTLE_HD Box3<double> arcBox(const Circle<double>& c, double limit) { return arcBox(c, arcSpan(limit)); }

}  // namespace settle::geo
