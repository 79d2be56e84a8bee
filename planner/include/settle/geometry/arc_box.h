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
/// s made to end at limit (the best angle so far, which falls as a search goes): its start's cos and sin are kept.
SETTLE_HD void followLimit(ArcSpan& s, double limit) {
  if (s.limit == limit) return;
  s.limit = limit;
  s.cos_d = std::cos(limit - s.from);
  s.sin_d = std::sin(limit - s.from);
}

/// Widens [lo, hi] to the extremes of one coordinate, centre + x cos s + y sin s, that lie in the sector s in
/// [0, span] (given its cos and sin): largest where (cos s, sin s) points along (x, y), least where it points against
/// it. That direction is past the start when y >= 0 and before the end when x sin(span) - y cos(span) >= 0 (within a
/// slack, which only grows the box; the caller's, one for all three coordinates): both must hold in a sector of at
/// most half a turn (Wide false), one in a wider.
template <bool Wide>
SETTLE_HD void arcExtreme(double x, double y, double centre, const ArcSpan& end, double slack, double& lo,
                          double& hi) {
  const double e = x * end.sin_d - y * end.cos_d;
  const bool top = Wide ? (y >= -slack || e >= -slack) : (y >= -slack && e >= -slack);
  const bool bottom = Wide ? (y <= slack || e <= slack) : (y <= slack && e <= slack);
  if (!top && !bottom) return;
  const double amp = std::sqrt(x * x + y * y);
  if (top) hi = maxT(hi, centre + amp);
  if (bottom) lo = minT(lo, centre - amp);
}

/// A box holding the points c.at(t), t in [end.from, end.limit]: the ends, and each coordinate's extreme (centre +-
/// its amplitude) where the direction of that extreme lies in the arc's sector. The circle is first turned to start at
/// end.from, so that the sector starts at 0; the sector tests are the signs of two cross products, no trigonometry,
/// and an amplitude's square root is taken only for an extreme inside the sector (for the short arcs of a window, few).
/// The sector's kind (a whole turn, more than half of one, at most half) is told once, not for each coordinate (W0 of
/// `settle bench base`: 1.3% fewer instructions in all).
SETTLE_HD Box3<double> arcBox(const Circle<double>& c, const ArcSpan& end) {
  const V3<double> u = end.cos_f * c.u + end.sin_f * c.w, w = end.cos_f * c.w - end.sin_f * c.u;
  const V3<double> p0 = c.center + u, p1 = c.center + end.cos_d * u + end.sin_d * w;
  Box3<double> b{{minT(p0.x, p1.x), minT(p0.y, p1.y), minT(p0.z, p1.z)},
                 {maxT(p0.x, p1.x), maxT(p0.y, p1.y), maxT(p0.z, p1.z)}};
  const double span = end.limit - end.from;
  if (span >= 2.0 * kPi<double>()) {  // the whole circle
    const V3<double> amp{std::sqrt(u.x * u.x + w.x * w.x), std::sqrt(u.y * u.y + w.y * w.y),
                         std::sqrt(u.z * u.z + w.z * w.z)};
    growBox(b, c.center - amp);
    growBox(b, c.center + amp);
    return b;
  }
  // the sector tests' rounding, 1e-9 (|x| + |y|) at most for every coordinate, from the radius (|u| = |w| = r): one
  // square root where each coordinate's own slack cost W0 of `settle bench base` 6% more instructions in all
  const double slack = 2e-9 * std::sqrt(norm2(c.u));
  if (span > kPi<double>()) {
    arcExtreme<true>(u.x, w.x, c.center.x, end, slack, b.lo.x, b.hi.x);
    arcExtreme<true>(u.y, w.y, c.center.y, end, slack, b.lo.y, b.hi.y);
    arcExtreme<true>(u.z, w.z, c.center.z, end, slack, b.lo.z, b.hi.z);
  } else {
    arcExtreme<false>(u.x, w.x, c.center.x, end, slack, b.lo.x, b.hi.x);
    arcExtreme<false>(u.y, w.y, c.center.y, end, slack, b.lo.y, b.hi.y);
    arcExtreme<false>(u.z, w.z, c.center.z, end, slack, b.lo.z, b.hi.z);
  }
  return b;
}

}  // namespace settle::geo
