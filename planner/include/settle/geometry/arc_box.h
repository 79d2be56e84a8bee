#pragma once
// The box of a circular arc: the cheap bound that the rotation search tests split planes and swept features against
// before any trigonometry.
#include "settle/geometry/primitives.h"

namespace settle::geo {

/// The end of an arc, limit, with its cosine and sine: computed once for all the arcs of a query that share it.
struct ArcEnd {
  double limit, cos_l, sin_l;
};
SETTLE_HD ArcEnd arcEnd(double limit) { return {limit, std::cos(limit), std::sin(limit)}; }

/// Whether the direction at angle atan2(y, x) lies in [0, end.limit] (or within a slack of it, which only grows the
/// boxes): the signs of two cross products, no trigonometry.
SETTLE_HD bool inArcSector(double x, double y, const ArcEnd& end) {
  if (end.limit >= 2.0 * kPi<double>()) return true;
  const double slack = 1e-9 * (absT(x) + absT(y));
  const bool past_start = y >= -slack;                                  // within (0, pi] of the start
  const bool before_end = x * end.sin_l - y * end.cos_l >= -slack;   // within (-pi, 0] of the end
  return end.limit <= kPi<double>() ? past_start && before_end : past_start || before_end;
}

/// A box holding the points c.at(t), t in [0, limit]: the ends, and each coordinate's extreme (centre +- its
/// amplitude) where the direction of that extreme lies in the arc's sector.
SETTLE_HD Box3<double> arcBox(const Circle<double>& c, const ArcEnd& end) {
  const V3<double> p0 = c.center + c.u, p1 = c.center + end.cos_l * c.u + end.sin_l * c.w;
  double lo[3] = {minT(p0.x, p1.x), minT(p0.y, p1.y), minT(p0.z, p1.z)};
  double hi[3] = {maxT(p0.x, p1.x), maxT(p0.y, p1.y), maxT(p0.z, p1.z)};
  for (int k = 0; k < 3; ++k) {
    // coordinate k is centre + u_k cos t + w_k sin t: largest where (cos t, sin t) points along (u_k, w_k)
    const double amp = std::sqrt(c.u[k] * c.u[k] + c.w[k] * c.w[k]);
    if (!(amp > 0.0)) continue;
    if (inArcSector(c.u[k], c.w[k], end)) hi[k] = maxT(hi[k], c.center[k] + amp);
    if (inArcSector(-c.u[k], -c.w[k], end)) lo[k] = minT(lo[k], c.center[k] - amp);
  }
  return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

SETTLE_HD Box3<double> arcBox(const Circle<double>& c, double limit) { return arcBox(c, arcEnd(limit)); }

}  // namespace settle::geo
