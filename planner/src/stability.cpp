#include "settle/stability.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "settle/static_equilibrium.h"

#include "backend_internal.h"

namespace settle {
namespace {

using Vec2 = Eigen::Vector2d;

// A support candidate (the paper's): a contact below the centre of mass whose normal pushes against gravity.
bool carries(const Contact& c, const Vec3& com, const Vec3& gravity) {
  return (c.point - com).dot(gravity) > 0 && c.normal.dot(-gravity) > 0.05;
}

double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// A plane through `origin` with normal n and an orthonormal basis (u, v) of it: where points meet 2D hulls.
struct PlaneFrame {
  Vec3 origin, u, v;
  PlaneFrame(const Vec3& n, const Vec3& o) : origin(o), u(n.unitOrthogonal()), v(n.cross(u)) {}
  Vec2 flat(const Vec3& p) const { return {(p - origin).dot(u), (p - origin).dot(v)}; }
  std::vector<Vec2> flat(const std::vector<Vec3>& ps) const {
    std::vector<Vec2> out;
    out.reserve(ps.size());
    for (const Vec3& p : ps) out.push_back(flat(p));
    return out;
  }
  Vec3 lift(const Vec2& q) const { return origin + q.x() * u + q.y() * v; }
  Vec3 along(const Vec2& d) const { return d.x() * u + d.y() * v; }  // a direction in the plane
};

Vec2 centroid(const std::vector<Vec2>& hull) {
  if (hull.size() < 3) {
    Vec2 c = Vec2::Zero();
    for (const Vec2& p : hull) c += p;
    return hull.empty() ? c : c / double(hull.size());
  }
  double a = 0;
  Vec2 c = Vec2::Zero();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2& p = hull[i];
    const Vec2& q = hull[(i + 1) % hull.size()];
    const double w = p.x() * q.y() - q.x() * p.y();
    a += w;
    c += w * (p + q);
  }
  return c / (3.0 * a);
}

struct Support {
  std::vector<Vec3> points;  // on the plane
  Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
  double area = -1;
};

// The plane holding the largest hull among `points`, normal oriented against `down`.
Support largestSupport(const std::vector<Vec3>& points, const Vec3& down, double tol) {
  Support best;
  auto consider = [&](const Vec3& p0, Vec3 n) {
    if (n.dot(down) > 0) n = -n;
    Support s;
    s.point = p0;
    s.normal = n;
    for (const Vec3& p : points)
      if (std::abs((p - p0).dot(n)) <= tol) s.points.push_back(p);
    s.area = polygonArea(convexHull2d(PlaneFrame(n, p0).flat(s.points)));
    if (s.area > best.area + 1e-12 || (best.area < 0)) best = s;
  };
  const size_t n = points.size();
  if (n == 0) return best;
  // Fewer than three points, or all on one line: the plane through them that faces most against gravity.
  auto lineNormal = [&](const Vec3& dir) {
    Vec3 nn = -down - dir * dir.dot(-down);
    return nn.norm() > 1e-9 ? nn.normalized() : dir.unitOrthogonal();
  };
  if (n == 1) {
    consider(points[0], -down);
    return best;
  }
  // Triples (all of them for the small sets contacts are; a strided subset beyond).
  const size_t stride = n > 24 ? n / 24 : 1;
  bool any = false;
  for (size_t i = 0; i < n; i += stride)
    for (size_t j = i + 1; j < n; j += stride)
      for (size_t k = j + 1; k < n; k += stride) {
        const Vec3 nn = (points[j] - points[i]).cross(points[k] - points[i]);
        if (nn.norm() <= 1e-12) continue;
        consider(points[i], nn.normalized());
        any = true;
      }
  if (!any || best.area <= 1e-14) {
    // Collinear: the line through the two furthest points.
    size_t a = 0, b = 1;
    double far = -1;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; j < n; ++j)
        if ((points[i] - points[j]).norm() > far) far = (points[i] - points[j]).norm(), a = i, b = j;
    const Vec3 dir = far > 0 ? Vec3((points[b] - points[a]).normalized()) : Vec3(down.unitOrthogonal());
    best = Support{};
    consider(points[a], lineNormal(dir));
  }
  return best;
}

// The way a hull tips for a point p near or outside it: across the hull edge nearest p (its outward normal), or from
// the nearest vertex toward p where that is nearer than any edge's inside. Counter-clockwise hull of 3 or more points.
Vec2 acrossNearestEdge(const std::vector<Vec2>& hull, const Vec2& p) {
  double best = INFINITY;
  Vec2 out(1, 0);
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    if (len2 <= 0) continue;
    const double t = (p - a).dot(ab) / len2;
    const Vec2 q = a + std::clamp(t, 0.0, 1.0) * ab;
    const double d = (p - q).norm();
    if (d >= best) continue;
    best = d;
    const Vec2 normal = Vec2(ab.y(), -ab.x()) / std::sqrt(len2);  // outward: right of a->b on a CCW hull
    // beyond an end of the edge and outside: from that vertex toward p; else across the edge
    out = (t > 0 && t < 1) || d < 1e-12 || (p - q).dot(normal) <= 0 ? normal : Vec2((p - q) / d);
  }
  return out;
}

// Projects onto the plane (p0, n) along g; false where g runs parallel to the plane.
bool projectAlong(const Vec3& c, const Vec3& g, const Vec3& p0, const Vec3& n, Vec3& out) {
  const double gn = g.dot(n);
  if (std::abs(gn) < 1e-9) return false;
  out = c + g * ((p0 - c).dot(n) / gn);
  return true;
}

}  // namespace

std::vector<Vec2> convexHull2d(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) { return (a - b).norm() < 1e-12; }),
            pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0) --k;
    hull[k++] = pts[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double polygonArea(const std::vector<Vec2>& hull) {
  if (hull.size() < 3) return 0;
  double a = 0;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2& p = hull[i];
    const Vec2& q = hull[(i + 1) % hull.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(a);
}

double insideDistance(const std::vector<Vec2>& hull, const Vec2& p) {
  if (hull.size() < 3) {
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < hull.size(); ++i) {
      const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
      const Vec2 ab = b - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      d = std::min(d, (a + t * ab - p).norm());
    }
    return hull.empty() ? -std::numeric_limits<double>::infinity() : -d;
  }
  double d = std::numeric_limits<double>::infinity();
  bool inside = true;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    const Vec2 ab = b - a;
    const double side = cross2(a, b, p) / ab.norm();  // positive left of a->b, i.e. inside a CCW hull
    if (side < 0) inside = false;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * ab - p).norm());
  }
  return inside ? d : -d;
}

Stability analyseStability(const Contacts& contacts, const Vec3& com, const Vec3& gravity,
                           const StabilityParams& params) {
  Stability s;
  s.com = com;
  s.gravity = gravity;
  // Support candidates: contacts below the centre of mass (the paper) that push against gravity.
  std::vector<Vec3> below;
  for (const Contact& c : contacts)
    if (carries(c, com, gravity)) below.push_back(c.point);
  if (below.empty()) {
    s.failure_direction = gravity;
    s.reason = "no support below the centre of mass";
    return s;
  }
  const Support primary = largestSupport(below, gravity, params.plane_tolerance);
  s.plane_point = primary.point;
  s.plane_normal = primary.normal;
  const PlaneFrame frame(primary.normal, primary.point);
  const std::vector<Vec2> hull = convexHull2d(frame.flat(primary.points));
  for (const Vec2& h : hull) s.hull.push_back(frame.lift(h));
  Vec3 projected;
  if (!projectAlong(com, gravity, primary.point, primary.normal, projected)) {
    s.failure_direction = gravity;
    s.reason = "the support plane is vertical";
    return s;
  }
  s.com_projection = projected;
  const Vec2 p2 = frame.flat(projected);
  const Vec2 c2 = centroid(hull);
  const double tilt = std::acos(std::clamp(primary.normal.dot(-gravity), -1.0, 1.0));
  // Inside, and far enough inside that a small tilt does not tip it: the edge is atan(d / h) away.
  const double height = std::abs((com - primary.point).dot(primary.normal));
  const bool inside = hull.size() >= 3 && insideDistance(hull, p2) > std::tan(params.tipping_angle) * height;
  if (tilt > std::atan(params.friction)) {
    // Steeper than friction holds: it slides down the plane.
    const Vec3 downhill = gravity - primary.normal * gravity.dot(primary.normal);
    s.failure_direction = downhill.norm() > 1e-12 ? Vec3(downhill.normalized()) : gravity;
    s.sliding = true;
    s.reason = "the support plane is steeper than the friction angle";
    return s;
  }
  if (inside) {
    s.stable = true;
    return s;
  }
  Vec2 f2 = p2 - c2;
  // The paper's direction, hull centre -> projected centre of mass, runs along a thin hull instead of across it (a
  // banana's or a lying can's few contacts): tip across the edge nearest the centre of mass, as a body does.
  if (hull.size() >= 3) f2 = acrossNearestEdge(hull, p2);
  if (hull.size() == 2) {
    // A line of support (an edge): the object tips about that line, so it fails across it.
    const Vec2 along = (hull[1] - hull[0]).normalized();
    f2 -= along * along.dot(f2);
    if (f2.norm() < 1e-12) f2 = Vec2(-along.y(), along.x());
  }
  if (f2.norm() < 1e-12) f2 = Vec2(1, 0);
  s.failure_direction = frame.along(f2).normalized();
  // Re-apply with the failure direction as gravity: a second support on that side (a wall), judged together with the
  // first under the true gravity.
  std::vector<Vec3> side;
  for (const Contact& c : contacts)
    if ((c.point - com).dot(s.failure_direction) > 0 && c.normal.dot(-s.failure_direction) > 1e-3 &&
        std::abs((c.point - primary.point).dot(primary.normal)) > params.plane_tolerance)
      side.push_back(c.point);
  if (!side.empty()) {
    const PlaneFrame level(gravity, Vec3::Zero());
    std::vector<Vec2> all = level.flat(primary.points);
    for (const Vec3& p : side) all.push_back(level.flat(p));
    const std::vector<Vec2> both = convexHull2d(all);
    const double lean_height = std::abs((com - primary.point).dot(gravity));
    if (both.size() >= 3 &&
        insideDistance(both, level.flat(com)) > std::tan(params.tipping_angle) * lean_height) {
      s.stable = true;
      s.leaning = true;
      s.gravity = s.failure_direction;
      s.hull.clear();
      const double h = primary.point.dot(gravity);
      for (const Vec2& q : both) s.hull.push_back(level.along(q) + h * gravity);
      s.com_projection = com + gravity * (h - com.dot(gravity));
      s.plane_point = primary.point;
      s.plane_normal = -gravity;
      s.failure_direction = Vec3::Zero();
      return s;
    }
  }
  s.reason = hull.size() < 3 ? "the support contacts span no area"
                             : "the centre of mass projects outside the support (or too near its edge)";
  return s;
}

namespace {

// Whether a hull corner (plane coordinates) lies at a contact on a sharp feature of the area.
bool onSharpFeature(const Vec2& corner, const std::vector<Vec2>& flat, const std::vector<bool>& level) {
  for (size_t i = 0; i < flat.size(); ++i)
    if (!level[i] && (flat[i] - corner).norm() < 1e-6) return true;
  return false;
}

void failAcross(Stability& s, const Vec3& direction, const char* reason) {
  s.stable = false;
  if (s.leaning) s.gravity = -s.plane_normal.normalized();  // a leaning pose kept the wall's direction there
  s.leaning = s.cradled = false;
  s.failure_direction = direction;
  s.reason = reason;
}

}  // namespace

void requireRoundedEdges(Stability& s, const Contacts& contacts, const std::vector<bool>& level,
                         const StabilityParams& params) {
  if (!s.stable || params.edge_radius <= 0 || s.hull.size() < 3 || level.size() != contacts.size()) return;
  const Vec3 n = s.plane_normal.normalized();
  const PlaneFrame frame(n, s.plane_point);
  std::vector<Vec2> flat;
  for (const Contact& c : contacts) flat.push_back(frame.flat(c.point));
  const std::vector<Vec2> hull = frame.flat(s.hull);
  double turn = 0;  // the hull's sense in this basis (a leaning pose's was made in another)
  for (size_t i = 0; i < hull.size(); ++i) turn += cross2(Vec2::Zero(), hull[i], hull[(i + 1) % hull.size()]);
  const Vec2 p = frame.flat(s.com_projection);
  const double needed = std::tan(params.tipping_angle) * std::abs((s.com - s.plane_point).dot(n));
  double worst = 0;
  Vec2 out = Vec2::Zero();
  for (size_t i = 0; i < hull.size(); ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
    if ((b - a).norm() < 1e-12 || !(onSharpFeature(a, flat, level) || onSharpFeature(b, flat, level))) continue;
    const double inside = (turn > 0 ? 1 : -1) * cross2(a, b, p) / (b - a).norm();
    const double short_by = needed + params.edge_radius - inside;
    if (short_by <= worst) continue;
    worst = short_by;
    const Vec2 e = (b - a).normalized();
    out = turn > 0 ? Vec2(e.y(), -e.x()) : Vec2(-e.y(), e.x());
  }
  if (worst > 0)
    failAcross(s, frame.along(out).normalized(),
               "the centre of mass projects too near a support edge on a wire or sharp edge of the area");
}

void requireSmoothSupport(Stability& s, const Contacts& contacts, const Contacts& support,
                          const StabilityParams& params) {
  if (!s.stable || s.leaning || s.cradled || support.size() != contacts.size()) return;
  const Vec3 n = s.plane_normal.normalized();
  const PlaneFrame frame(n, s.plane_point);
  std::vector<Vec2> points;
  bool moved = false;
  for (size_t i = 0; i < contacts.size(); ++i) {
    const Contact& c = contacts[i];
    // the contacts that held it in analyseStability: below the centre of mass, pushing up, on its plane
    if (!carries(c, s.com, s.gravity) || std::abs((c.point - s.plane_point).dot(n)) > params.plane_tolerance)
      continue;
    points.push_back(frame.flat(support[i].point));
    moved = moved || support[i].point != c.point;
  }
  if (!moved) return;
  const std::vector<Vec2> hull = convexHull2d(points);
  const Vec2 p = frame.flat(s.com_projection);
  const double needed = std::tan(params.tipping_angle) * std::abs((s.com - s.plane_point).dot(n));
  if (hull.size() >= 3 && insideDistance(hull, p) > needed) return;
  Vec2 out(1, 0);
  if (hull.size() >= 3) {
    out = acrossNearestEdge(hull, p);
  } else if (hull.size() == 2) {  // a line of support: it rolls off across the line, to the side of the centre of mass
    const Vec2 along = (hull[1] - hull[0]).normalized();
    out = (p - hull[0]) - along * along.dot(p - hull[0]);
    if (out.norm() < 1e-12) out = Vec2(-along.y(), along.x());
  } else if (hull.size() == 1 && (p - hull[0]).norm() > 1e-12) {
    out = p - hull[0];
  }
  failAcross(s, frame.along(out.normalized()).normalized(),
             "a curved part of the object rests on a wire or edge at a point and rolls off it (only its facets' width "
             "held it)");
}

namespace {
/// The torque arm the equilibrium tests scale torques by: the contacts' reach from the centre of mass.
double torqueArm(const Contacts& contacts, const Vec3& com) {
  double arm = 1e-6;
  for (const Contact& c : contacts) arm = std::max(arm, (c.point - com).norm());
  return arm;
}
}  // namespace

void requireBalance(Stability& s, const Contacts& contacts, const StabilityParams& params) {
  if (!s.stable) return;
  const Vec3 g = s.leaning ? Vec3(-s.plane_normal.normalized()) : Vec3(s.gravity.normalized());
  const double scale = torqueArm(contacts, s.com);
  EquilibriumParams ep;
  ep.friction = params.friction;
  Vec3 weakest;
  const bool held = params.tipping_angle > 0
                        ? balanceMargin(contacts, s.com, g, scale, params.tipping_angle, ep, &weakest) >=
                              params.tipping_angle
                        : balances(contacts, s.com, g, scale, ep);
  if (held) return;
  failAcross(s, weakest.norm() > 0.5 ? weakest : g,
             "no contact forces inside the friction cones balance the weight, tilted by the tipping angle");
}

void acceptBalanced(Stability& s, const Contacts& contacts, const Vec3& gravity, const StabilityParams& params) {
  if (s.stable || contacts.empty()) return;
  const Vec3 g = gravity.normalized();
  std::vector<Vec3> pushing;  // the contacts that carry weight: their normals push against gravity
  double lowest = -INFINITY;
  for (const Contact& c : contacts)
    if (c.normal.dot(-g) > 0.05) pushing.push_back(c.point), lowest = std::max(lowest, c.point.dot(g));
  const PlaneFrame level(g, Vec3::Zero());
  const std::vector<Vec2> hull = convexHull2d(level.flat(pushing));
  if (hull.size() < 3) return;
  const double scale = torqueArm(contacts, s.com);
  EquilibriumParams ep;
  ep.friction = params.friction;
  if (!balancesTilted(contacts, s.com, g, scale, params.tipping_angle, ep)) return;
  s.stable = true;
  s.cradled = true;
  s.leaning = s.sliding = false;
  s.gravity = g;
  s.plane_normal = -g;
  s.plane_point = lowest * g;
  s.hull.clear();
  for (const Vec2& q : hull) s.hull.push_back(level.along(q) + lowest * g);
  s.com_projection = s.com + g * (lowest - s.com.dot(g));
  s.failure_direction = Vec3::Zero();
  s.reason.clear();
}

double tippingMargin(const Stability& s) {
  if (s.hull.size() < 3) return 0;
  // a leaning pose keeps the true gravity as its plane's normal (its `gravity` is the failure direction)
  const Vec3 up = s.leaning ? Vec3(s.plane_normal.normalized()) : Vec3(-s.gravity.normalized());
  Vec3 mid = Vec3::Zero();
  for (const Vec3& p : s.hull) mid += p;
  mid /= double(s.hull.size());
  double least = INFINITY;
  for (size_t i = 0; i < s.hull.size(); ++i) {
    const Vec3& a = s.hull[i];
    const Vec3 e = s.hull[(i + 1) % s.hull.size()] - a;
    if (e.norm() < 1e-12) continue;
    const Vec3 along = e.normalized();
    auto across = [&](const Vec3& x) { return Vec3(x - along * along.dot(x)); };
    const Vec3 vertical = across(up);
    if (vertical.norm() < 1e-9) return 0;  // an edge along gravity: no level support
    const Vec3 y = vertical.normalized();
    Vec3 inward = across(mid - a);
    inward -= y * y.dot(inward);
    if (inward.norm() < 1e-12) continue;
    const Vec3 x = inward.normalized();
    const Vec3 r = across(s.com - a);
    least = std::min(least, std::atan2(r.dot(x), r.dot(y)));
  }
  return std::isfinite(least) ? least : 0;
}

double levelMargin(const Stability& s, const Contacts& contacts, const std::vector<bool>& level,
                   const StabilityParams& params) {
  if (!s.stable || s.hull.size() < 3 || level.size() != contacts.size()) return 0;
  // a leaning pose keeps the true gravity as its plane's normal and the wall's direction as its `gravity`
  const Vec3 g = s.leaning ? Vec3(-s.plane_normal.normalized()) : Vec3(s.gravity.normalized());
  const Vec3 n = s.plane_normal.normalized();
  std::vector<Vec3> points;
  for (size_t i = 0; i < contacts.size(); ++i) {
    if (!level[i]) continue;
    const Contact& c = contacts[i];
    const bool below = carries(c, s.com, g);
    if (!s.leaning && below && std::abs((c.point - s.plane_point).dot(n)) <= params.plane_tolerance)
      points.push_back(c.point);
    if (s.leaning && (below || ((c.point - s.com).dot(s.gravity) > 0 && c.normal.dot(-s.gravity) > 1e-3)))
      points.push_back(c.point);
  }
  if (points.size() < 3) return 0;
  // onto the support plane (along its normal; along gravity for a leaning pose, whose plane is level)
  const PlaneFrame frame(n, s.plane_point);
  const std::vector<Vec2> flat = frame.flat(points);
  Stability level_support = s;
  level_support.leaning = false;
  level_support.gravity = g;
  level_support.hull.clear();
  for (const Vec2& h : convexHull2d(flat)) level_support.hull.push_back(frame.lift(h));
  return level_support.hull.size() < 3 ? 0.0 : std::max(0.0, tippingMargin(level_support));
}

double steadyMargin(const Stability& s, const Contacts& contacts, const std::vector<bool>& level,
                    const StabilityParams& params) {
  const bool on_a_face = std::find(level.begin(), level.end(), true) != level.end();
  return on_a_face ? levelMargin(s, contacts, level, params) : std::max(0.0, tippingMargin(s));
}

double placementQuality(const Stability& s) { return placementQuality(s, tippingMargin(s)); }

double placementQuality(const Stability& s, double level_margin) {
  if (!s.stable || s.hull.size() < 3) return 0;
  const Vec3 n = s.plane_normal.normalized();
  const PlaneFrame frame(n, s.plane_point);
  const std::vector<Vec2> hull = convexHull2d(frame.flat(s.hull));
  const double area = polygonArea(hull);
  const double height = std::abs((s.com - s.plane_point).dot(n));
  const double compact = std::sqrt(area) / (std::sqrt(area) + height);
  const Vec2 p = frame.flat(s.com_projection);
  const double dc = insideDistance(hull, centroid(hull));
  const double centric = dc > 0 ? std::clamp(insideDistance(hull, p) / dc, 0.0, 1.0) : 0.0;
  const double steady = std::min(1.0, std::tan(std::clamp(level_margin, 0.0, M_PI / 4)));
  return (compact + centric + steady) / 3.0;
}

}  // namespace settle
