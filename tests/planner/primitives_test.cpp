// Feature-pair primitives on cases with known answers.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "settle/geometry/primitives.h"

namespace settle::geo {
namespace {

using V = V3<double>;
const Tri<double> kFloor{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 1}};
constexpr double kTol = 1e-6;

TEST(TranslateVertexTriangle, HitsAtTheHeight) {
  EXPECT_NEAR(translateVertexTriangle(V{0, 0, 0.3}, V{0, 0, -1}, kFloor, kTol, 10.0), 0.3, 1e-15);
  // A slanted approach travels further.
  const double s = 1 / std::sqrt(2.0);
  EXPECT_NEAR(translateVertexTriangle(V{0, 0, 0.3}, V{s, 0, -s}, kFloor, kTol, 10.0), 0.3 * std::sqrt(2.0), 1e-14);
  EXPECT_LT(translateVertexTriangle(V{0, 0, 0.3}, V{0, 0, -1}, kFloor, kTol, 0.2), 0.0);  // beyond the limit
  EXPECT_LT(translateVertexTriangle(V{5, 0, 0.3}, V{0, 0, -1}, kFloor, kTol, 10.0), 0.0);  // misses
  EXPECT_LT(translateVertexTriangle(V{0, 0, 0.3}, V{0, 0, 1}, kFloor, kTol, 10.0), 0.0);   // away
}

TEST(TranslateVertexTriangle, StartContactStopsOnlyWhenDrivenInward) {
  EXPECT_EQ(translateVertexTriangle(V{0, 0, 0.5 * kTol}, V{0, 0, -1}, kFloor, kTol, 1.0), 0.0);
  EXPECT_LT(translateVertexTriangle(V{0, 0, -0.5 * kTol}, V{0, 0, 1}, kFloor, kTol, 1.0), 0.0);  // leaves
  EXPECT_LT(translateVertexTriangle(V{0, 0, 0}, V{1, 0, 0}, kFloor, kTol, 1.0), 0.0);            // slides
}

TEST(TranslateEdgeEdge, CrossingRidgesMeetAtTheGap) {
  const EdgeSeg<double> moving{{-1, 0, 0.25}, {1, 0, 0.25}, {0, 0, -1}};
  const EdgeSeg<double> fixed{{0, -1, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_NEAR(translateEdgeEdge(moving, V{0, 0, -1}, fixed, kTol, 1.0), 0.25, 1e-15);
  // Offset so the crossing falls outside the fixed segment: no contact.
  const EdgeSeg<double> off{{-1, 2, 0.25}, {1, 2, 0.25}, {0, 0, -1}};
  EXPECT_LT(translateEdgeEdge(off, V{0, 0, -1}, fixed, kTol, 1.0), 0.0);
  // Touching: pushing in stops at once, pulling away does not stop.
  const EdgeSeg<double> touching{{-1, 0, 0}, {1, 0, 0}, {0, 0, -1}};
  EXPECT_EQ(translateEdgeEdge(touching, V{0, 0, -1}, fixed, kTol, 1.0), 0.0);
  EXPECT_LT(translateEdgeEdge(touching, V{0, 0, 1}, fixed, kTol, 1.0), 0.0);
}

TEST(RotateVertexTriangle, ReachesThePlaneAtTheAnalyticAngle) {
  // A point at radius 0.2 from an axis along x at height 0.1, turning down: meets z = 0 where 0.1 - 0.2 sin t = 0.
  const V axis_point{0, 0, 0.1}, axis{-1, 0, 0};
  const double t = rotateVertexTriangle(V{0, 0.2, 0.1}, axis_point, axis, kFloor, kTol, M_PI);
  EXPECT_NEAR(t, M_PI / 6, 1e-14);
  // The other sense goes up and around: it reaches the plane after pi + pi/6, beyond the limit.
  EXPECT_LT(rotateVertexTriangle(V{0, 0.2, 0.1}, axis_point, V{1, 0, 0}, kFloor, kTol, M_PI), 0.0);
  EXPECT_NEAR(rotateVertexTriangle(V{0, 0.2, 0.1}, axis_point, V{1, 0, 0}, kFloor, kTol, 2 * M_PI),
              M_PI + M_PI / 6, 1e-13);
}

TEST(RotateVertexTriangle, PivotAndStartContacts) {
  // On the axis: never stops.
  EXPECT_LT(rotateVertexTriangle(V{0, 0, 0}, V{0, 0, 0}, V{1, 0, 0}, kFloor, kTol, M_PI), 0.0);
  // Resting on the floor at y = 0.2 from an axis along x through the origin: +x turns it up (leaves), -x drives it in.
  EXPECT_LT(rotateVertexTriangle(V{0, 0.2, 0}, V{0, 0, 0}, V{1, 0, 0}, kFloor, kTol, M_PI - 0.01), 0.0);
  EXPECT_EQ(rotateVertexTriangle(V{0, 0.2, 0}, V{0, 0, 0}, V{-1, 0, 0}, kFloor, kTol, M_PI), 0.0);
}

// The sector pass before a crossing's inside test never drops a direction whose angle lies in [0, limit], and drops
// those clearly outside it, for sectors narrower and wider than pi; the whole turn drops none.
TEST(InSector, KeepsEveryAngleInTheSectorAndDropsTheRest) {
  int dropped = 0;
  for (double limit : {1e-4, 0.3, 1.5, M_PI - 1e-9, M_PI, M_PI + 0.2, 5.0, 2 * M_PI - 1e-6, 2 * M_PI}) {
    for (int i = 0; i < 20000; ++i) {
      const double t = 2 * M_PI * i / 20000.0 - 1e-3;  // a little before 0 too, and up to just below 2 pi
      const double wrapped = std::atan2(std::sin(t), std::cos(t));
      const double ang = wrapped < 0 ? wrapped + 2 * M_PI : wrapped;  // as rotateCircleTriangle takes it
      const bool kept = inSector(std::cos(t), std::sin(t), std::cos(limit), std::sin(limit), limit);
      if (ang <= limit) EXPECT_TRUE(kept) << "limit " << limit << " angle " << ang;
      if (ang > limit + 1e-6 && ang < 2 * M_PI - 1e-6) {
        EXPECT_FALSE(kept) << "limit " << limit << " angle " << ang;
        dropped += !kept;
      }
    }
  }
  EXPECT_GT(dropped, 50000);
}

// The box pass before a vertex's test against a triangle keeps every triangle the vertex could be found touching: a
// point within tol of the box that insideTriangle accepts (within tol of the plane, and up to tol outside the edges,
// where slivers and tilted triangles reach furthest past their own boxes), and it drops boxes clearly away; the reach
// is one box for every triangle no wider than the extent it is given (the triangle's own, or a whole mesh's).
TEST(TriangleReach, KeepsEveryTriangleAPointOfTheBoxCanTouch) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  auto unit = [&] {
    for (;;) {
      const V v{u(rng), u(rng), u(rng)};
      if (norm(v) > 0.1 && norm(v) < 1) return (1 / norm(v)) * v;
    }
  };
  const double tol = 1e-3;
  int kept = 0, dropped = 0;
  for (int i = 0; i < 20000; ++i) {
    const V a{u(rng), u(rng), u(rng)};
    const V b = a + 0.1 * unit(), c = (i % 4 == 0 ? b + 1e-3 * unit() : a + 0.1 * unit());  // a quarter slivers
    const V n = cross(b - a, c - a);
    if (!(norm(n) > 1e-12)) continue;
    const Tri<double> t{a, b, c, (1 / norm(n)) * n};
    Box3<double> tb{a, a};
    growBox(tb, b);
    growBox(tb, c);
    // a point near a corner or an edge, pushed out in the plane and off it by up to about the tolerance
    std::uniform_real_distribution<double> w(0, 1);
    double wa = w(rng), wb = w(rng) * (1 - wa);
    const V on = a + wb * (b - a) + (1 - wa - wb) * (c - a);
    const V q = on + 1.5 * tol * w(rng) * unit();
    if (!insideTriangle(t, q, tol)) continue;
    const V x = q + 0.999 * tol * unit();
    const Box3<double> box = i % 2 ? Box3<double>{x, x} : inflated(Box3<double>{x, x}, 0.01 * w(rng));
    const V own = tb.hi - tb.lo, mesh{2.0, 2.0, 2.0};
    EXPECT_TRUE(boxesOverlap(tb, triangleReach(box, tol, own))) << "triangle " << i;
    EXPECT_TRUE(boxesOverlap(tb, triangleReach(box, tol, mesh))) << "triangle " << i;
    ++kept;
    // the same box moved away from the triangle's box by 3 tolerances along an axis
    const int k = i % 3;
    Box3<double> away = box;
    const double shift = tb.hi[k] - box.lo[k] + 3 * tol;
    away.lo = away.lo + shift * V{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
    away.hi = away.hi + shift * V{k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0};
    dropped += !boxesOverlap(tb, triangleReach(away, tol, own)) && !boxesOverlap(tb, triangleReach(away, tol, mesh));
  }
  EXPECT_GT(kept, 5000);
  EXPECT_EQ(dropped, kept);
}

TEST(RotateEdgeEdge, SweptRidgeMeetsFixedRidgeAtTheAnalyticAngle) {
  // A ridge along x, 0.1 from an axis along -x through (0, 0, 0.05), turning down onto a ridge along y at z = 0:
  // it meets z = 0 where 0.05 - 0.1 sin t = 0, t = pi/6.
  const EdgeSeg<double> moving{{-0.5, 0.1, 0.05}, {0.5, 0.1, 0.05}, {0, 1, 0}};
  const EdgeSeg<double> fixed{{0, -0.5, 0}, {0, 0.5, 0}, {0, 0, 1}};
  const double t = rotateEdgeEdge(moving, V{0, 0, 0.05}, V{-1, 0, 0}, fixed, kTol, M_PI);
  EXPECT_NEAR(t, M_PI / 6, 1e-12);
  // A skew case: the moving edge tilted in x-y. Check the answer is a true crossing by evaluating the geometry.
  const EdgeSeg<double> skew{{-0.5, 0.05, 0.05}, {0.5, 0.15, 0.05}, {0, 1, 0}};
  const double ts = rotateEdgeEdge(skew, V{0, 0, 0.05}, V{-1, 0, 0}, fixed, kTol, M_PI);
  ASSERT_GT(ts, 0.0);
  // At x = 0 the skew edge is at radius 0.1 as well, so the crossing on the fixed ridge is also at pi/6.
  EXPECT_NEAR(ts, M_PI / 6, 1e-12);
}

TEST(Primitives, FloatMatchesDouble) {
  const Tri<float> floor_f{{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 1}};
  const float tf = rotateVertexTriangle(V3<float>{0, 0.2f, 0.1f}, V3<float>{0, 0, 0.1f}, V3<float>{-1, 0, 0},
                                        floor_f, 1e-5f, float(M_PI));
  EXPECT_NEAR(tf, M_PI / 6, 1e-5);
}

TEST(Closest, PointTriangleAndSegments) {
  const V c = closestOnTriangle(V{0, 0, 0.5}, kFloor);
  EXPECT_NEAR(c.z, 0.0, 1e-15);
  const V corner = closestOnTriangle(V{3, -3, 1}, kFloor);
  EXPECT_NEAR(corner.x, 1.0, 1e-15);
  EXPECT_NEAR(corner.y, -1.0, 1e-15);
  double s, t;
  closestSegmentSegment(V{-1, 0, 1}, V{1, 0, 1}, V{0, -1, 0}, V{0, 1, 0}, s, t);
  EXPECT_NEAR(s, 0.5, 1e-15);
  EXPECT_NEAR(t, 0.5, 1e-15);
}

}  // namespace
}  // namespace settle::geo
