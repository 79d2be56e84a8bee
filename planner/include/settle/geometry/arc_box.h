#pragma once
// The box of a circular arc: the cheap bound that the rotation search tests split planes and swept features against
// before any trigonometry.
#include "settle/geometry/cylinder_bounds.h"
#include "settle/geometry/primitives.h"

namespace settle::geo {

/// A box holding the points c.at(t), t in [0, limit]: the ends, and each coordinate's extreme (centre +- its
/// amplitude) where the angle of that extreme lies in the range. The angles come from atan2Fast; an extreme within its
/// slack of the range is taken in as well, which only grows the box.
SETTLE_HD Box3<double> arcBox(const Circle<double>& c, double limit) {
  const V3<double> p0 = c.center + c.u, p1 = c.at(limit);
  double lo[3] = {minT(p0.x, p1.x), minT(p0.y, p1.y), minT(p0.z, p1.z)};
  double hi[3] = {maxT(p0.x, p1.x), maxT(p0.y, p1.y), maxT(p0.z, p1.z)};
  const double two_pi = 2.0 * kPi<double>();
  auto reached = [&](double t) {  // t in [0, 2 pi)
    return t <= limit + kAngleSlack || t >= two_pi - kAngleSlack;
  };
  for (int k = 0; k < 3; ++k) {
    const double amp = std::sqrt(c.u[k] * c.u[k] + c.w[k] * c.w[k]);
    if (!(amp > 0.0)) continue;
    double t_max = atan2Fast(c.w[k], c.u[k]);  // coordinate k is centre + amp cos(t - t_max)
    if (t_max < 0.0) t_max += two_pi;
    const double t_min = t_max >= kPi<double>() ? t_max - kPi<double>() : t_max + kPi<double>();
    if (reached(t_max)) hi[k] = maxT(hi[k], c.center[k] + amp);
    if (reached(t_min)) lo[k] = minT(lo[k], c.center[k] - amp);
  }
  return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

}  // namespace settle::geo
