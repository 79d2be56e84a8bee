// The rotation search over the hierarchies (geometry/turn_clusters.h) against brute force on cases chosen to break
// its culls: vertices exactly on the axis, arcs that wrap past 2 pi, starts in contact, axes through both meshes; and
// its bounds (swept balls, spans about the axis, arc boxes) against sampled points.
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "settle/geometry/queries.h"
#include "settle/mesh_data.h"
#include "settle/shapes.h"
#include "geo_support.h"

namespace settle {
namespace {

using geo::V3;
constexpr double kTol = 1e-6;

using test::rigid;
using test::v3;

/// Both searches on one rotation of `moving` at pose m2f (fixed frame = world) about (point, axis).
struct Both {
  geo::FirstContact kd, brute;
};
Both rotateBoth(const MeshData& moving, const MeshData& fixed, const Pose& m2f, const Vec3& point, const Vec3& axis,
                double limit, double kd_from = 0.0) {
  const Pose f2m = m2f.inverse();
  const Vec3 a = axis.normalized();
  auto run = [&](auto search) {
    using S = decltype(search);
    return geo::rotateFirstContact<S>(moving.view(), fixed.view(), rigid(m2f), rigid(f2m), v3(point), v3(a),
                                      v3(f2m * point), v3(f2m.linear() * a), limit, kTol,
                                      std::is_same_v<S, geo::KdSearch> ? kd_from : 0.0);
  };
  return {run(geo::KdSearch{}), run(geo::BruteSearch{})};
}

void expectSame(const Both& b, const std::string& what) {
  EXPECT_EQ(b.kd.hit, b.brute.hit) << what;
  if (b.kd.hit && b.brute.hit) EXPECT_NEAR(b.kd.amount, b.brute.amount, 1e-9) << what;
}

Pose randomPose(std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pose p = Pose::Identity();
  p.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  p.translation() = spread * Vec3(u(rng), u(rng), u(rng));
  return p;
}

TEST(RotateClusters, HierarchiesHoldEveryPrimitiveOnce) {
  const MeshData m(makeSphere(0.1), kTol);
  // Each leaf's box holds its vertices (edges' ends), inflated, each inner node's its children's, every primitive is
  // in exactly one leaf, and each node's ball holds what its box holds.
  auto holds = [](const geo::Box3<double>& outer, V3<double> p) {
    return outer.lo.x <= p.x && outer.lo.y <= p.y && outer.lo.z <= p.z && outer.hi.x >= p.x && outer.hi.y >= p.y &&
           outer.hi.z >= p.z;
  };
  auto check = [&](const geo::BvhView& b, size_t count, auto&& points_of) {
    ASSERT_GT(b.node_count, 0u);
    std::vector<int> seen(count, 0);
    for (uint32_t n = 0; n < b.node_count; ++n) {
      const geo::BvhNode& node = b.nodes[n];
      if (node.count > 0) {
        EXPECT_LE(node.count, static_cast<uint32_t>(geo::kBvhMaxLeaf));
        for (uint32_t i = 0; i < node.count; ++i) {
          ++seen[b.prims[node.index + i]];
          for (const V3<double>& p : points_of(b.prims[node.index + i])) {
            EXPECT_TRUE(holds(node.box, p + V3<double>{kTol, kTol, kTol} * 0.999));
            EXPECT_TRUE(holds(node.box, p - V3<double>{kTol, kTol, kTol} * 0.999));
          }
        }
      } else {
        for (uint32_t child : {n + 1, node.index}) {
          EXPECT_TRUE(holds(node.box, b.nodes[child].box.lo));
          EXPECT_TRUE(holds(node.box, b.nodes[child].box.hi));
        }
      }
    }
    for (int s : seen) EXPECT_EQ(s, 1);
    // Each node's ball holds the inflated boxes of the primitives below it, and is no wider
    // than the box's own.
    auto ballHolds = [&](auto&& self, uint32_t n, const geo::BvhNode& ball) -> void {
      const geo::BvhNode& node = b.nodes[n];
      if (node.count == 0) {
        self(self, n + 1, ball);
        self(self, node.index, ball);
        return;
      }
      const V3<double> c = ball.centre;
      for (uint32_t i = 0; i < node.count; ++i)
        for (const V3<double>& p : points_of(b.prims[node.index + i]))
          for (int k = 0; k < 8; ++k) {
            const V3<double> corner{p.x + (k & 1 ? kTol : -kTol), p.y + (k & 2 ? kTol : -kTol),
                                    p.z + (k & 4 ? kTol : -kTol)};
            EXPECT_LE(geo::norm(corner - c), ball.radius * (1 + 1e-12));
          }
    };
    for (uint32_t n = 0; n < b.node_count; ++n) {
      ballHolds(ballHolds, n, b.nodes[n]);
      EXPECT_LE(b.nodes[n].radius, 0.5 * geo::norm(b.nodes[n].box.hi - b.nodes[n].box.lo) * (1 + 1e-12));
    }
  };
  check(m.view().vertex_bvh, m.vertices().size(),
        [&](uint32_t i) { return std::vector<V3<double>>{m.vertices()[i]}; });
  check(m.view().edge_bvh, m.edges().size(),
        [&](uint32_t i) { return std::vector<V3<double>>{m.edges()[i].p, m.edges()[i].q}; });
}

// The small shapes the random rotations turn: case i turns mover(i) against fixed(i).
struct RandomShapes {
  const MeshData sphere{makeSphere(0.05, 8, 12), kTol}, box{makeBox({-0.03, -0.02, -0.01}, {0.03, 0.02, 0.01}), kTol};
  const MeshData cyl{makeCylinder(0.02, 0.08, 10), kTol}, floor{makePlane(0.3, 0.0, 6), kTol};
  const MeshData& mover(int i) const { return *std::array<const MeshData*, 3>{&sphere, &box, &cyl}[i % 3]; }
  const MeshData& fixed(int i) const { return *std::array<const MeshData*, 3>{&floor, &box, &sphere}[(i / 3) % 3]; }
};

// Random sphere / box / cylinder pairs at random poses and axes, through or beside the meshes, limits up to 2 pi.
TEST(RotateClusters, MatchesBruteForceOnRandomRotations) {
  std::mt19937_64 rng(11);
  const RandomShapes shapes;
  std::uniform_real_distribution<double> u(-1.0, 1.0), lim(0.1, 2 * M_PI);
  int hits = 0;
  for (int i = 0; i < 600; ++i) {
    const MeshData& m = shapes.mover(i);
    const MeshData& f = shapes.fixed(i);
    const Pose pose = randomPose(rng, 0.08);
    const Vec3 point = 0.08 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 axis(u(rng), u(rng), u(rng));
    const Both b = rotateBoth(m, f, pose, point, axis, lim(rng));
    hits += b.brute.hit;
    expectSame(b, "random case " + std::to_string(i));
  }
  EXPECT_GT(hits, 100);
}

// Told that no contact comes before `from` (the grouped rounds know it of their second and later rounds), the search
// starts its windows there and gives the same answer: from anywhere up to the first contact, or up to the limit when
// there is none.
TEST(RotateClusters, AStartWithoutContactBeforeItGivesTheSameAnswer) {
  std::mt19937_64 rng(23);
  const RandomShapes shapes;
  std::uniform_real_distribution<double> u(-1.0, 1.0), lim(0.1, 2 * M_PI), share(0.0, 1.0);
  int late = 0;
  for (int i = 0; i < 600; ++i) {
    const Pose pose = randomPose(rng, 0.08);
    const Vec3 point = 0.08 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 axis(u(rng), u(rng), u(rng));
    const double limit = lim(rng);
    const MeshData& m = shapes.mover(i);
    const MeshData& f = shapes.fixed(i);
    const Both whole = rotateBoth(m, f, pose, point, axis, limit);
    if (whole.brute.hit && whole.brute.amount < 1e-9) continue;  // no start comes before a contact at 0
    const double from = share(rng) * (whole.brute.hit ? whole.brute.amount : limit);
    late += from > 0.5;
    expectSame(rotateBoth(m, f, pose, point, axis, limit, from), "case " + std::to_string(i) + " from " +
                                                                      std::to_string(from));
  }
  EXPECT_GT(late, 50);  // starts past the first window arise
}

// A mesh's triangle boxes (MeshView::tri_boxes) are those of its corners, and a view without them (triangleBox then
// computes each) answers every rotation the same.
TEST(RotateClusters, TriangleBoxesAreTheCornersBoxes) {
  std::mt19937_64 rng(31);
  const RandomShapes shapes;
  for (const MeshData* m : {&shapes.sphere, &shapes.box, &shapes.cyl, &shapes.floor}) {
    ASSERT_NE(m->view().tri_boxes, nullptr);
    for (size_t j = 0; j < m->tris().size(); ++j) {
      const geo::Tri<double>& t = m->tris()[j];
      const geo::Box3<double>& b = m->view().tri_boxes[j];
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(b.lo[k], std::min({t.a[k], t.b[k], t.c[k]}));
        EXPECT_EQ(b.hi[k], std::max({t.a[k], t.b[k], t.c[k]}));
      }
    }
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0), lim(0.1, 2 * M_PI);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const MeshData& m = shapes.mover(i);
    const MeshData& f = shapes.fixed(i);
    const Pose m2f = randomPose(rng, 0.08), f2m = m2f.inverse();
    const Vec3 point = 0.08 * Vec3(u(rng), u(rng), u(rng)), a = Vec3(u(rng), u(rng), u(rng)).normalized();
    const double limit = lim(rng);
    auto rotate = [&](const geo::MeshView& mv, const geo::MeshView& fv) {
      return geo::rotateFirstContact<geo::KdSearch>(mv, fv, rigid(m2f), rigid(f2m), v3(point), v3(a), v3(f2m * point),
                                                    v3(f2m.linear() * a), limit, kTol);
    };
    geo::MeshView m_bare = m.view(), f_bare = f.view();
    m_bare.tri_boxes = f_bare.tri_boxes = nullptr;
    const geo::FirstContact with = rotate(m.view(), f.view()), without = rotate(m_bare, f_bare);
    hits += with.hit;
    EXPECT_EQ(with.hit, without.hit) << "case " << i;
    EXPECT_EQ(with.amount, without.amount) << "case " << i;
  }
  EXPECT_GT(hits, 50);
}

// A finely meshed ball swinging down onto the highest corner of a small tilted box: a fixed vertex against a moving
// face stops it, the pair kind the fixed vertex clusters find, small enough for the clusters' culls to matter.
TEST(RotateClusters, FixedCornerStopsASwingingBall) {
  const MeshData plate(makeSphere(0.1, 24, 48), kTol);
  const MeshData cube(makeBox({-0.02, -0.02, -0.02}, {0.02, 0.02, 0.02}), kTol);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    // The cube is fixed: the world is its frame, so the plate's pose carries the cube's tilt inverted.
    const Pose tilt = randomPose(rng, 0.0);
    const Pose plate_pose = tilt.inverse() * Pose(Eigen::Translation3d(0.02 * u(rng), 0.02 * u(rng), 0.16));
    const Vec3 point = tilt.inverse() * Vec3(0.0, 0.25, 0.16);
    const Vec3 axis = tilt.inverse().linear() * Vec3(i % 2 ? 1.0 : -1.0, 0.05 * u(rng), 0.0);
    const Both b = rotateBoth(plate, cube, plate_pose, point, axis, 2 * M_PI);
    hits += b.brute.hit;
    expectSame(b, "ball case " + std::to_string(i));
  }
  EXPECT_GT(hits, 100);
}

// Axes through vertices of the moving mesh (they do not move), of the fixed mesh, and along a box edge.
TEST(RotateClusters, AxisThroughVertices) {
  const MeshData box(makeBox({0, 0, 0}, {0.1, 0.1, 0.1}), kTol), floor(makePlane(0.5, 0.0, 4), kTol);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    Pose pose = Pose(Eigen::AngleAxisd(0.3 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()));
    pose.translation() = Vec3(0.1 * u(rng), 0.1 * u(rng), 0.02 + 0.05 * std::abs(u(rng)));
    // the axis passes through a corner of the box (in the world), sometimes along an edge of it
    const Vec3 corner = pose * Vec3((i & 1) * 0.1, (i & 2) * 0.05, (i & 4) * 0.025);
    const Vec3 axis = i % 5 == 0 ? Vec3(pose.linear() * Vec3(1, 0, 0)) : Vec3(u(rng), u(rng), u(rng));
    const Both b = rotateBoth(box, floor, pose, corner, axis, i % 2 ? M_PI : 2 * M_PI);
    hits += b.brute.hit;
    expectSame(b, "corner axis " + std::to_string(i));
    // an axis through a vertex of the floor (the plane's grid point at the origin)
    const Both c = rotateBoth(box, floor, pose, Vec3(0, 0, 0), axis, 2 * M_PI);
    expectSame(c, "floor vertex axis " + std::to_string(i));
  }
  EXPECT_GT(hits, 50);
}

// Contacts just behind the start: the turn must wrap almost all the way round (arcs crossing 2 pi and the angle wrap
// of the node culls), and resting starts where the first contact is at 0 or just after leaving one.
TEST(RotateClusters, WrapPastTwoPiAndStartsInContact) {
  const MeshData cube(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}), kTol), floor(makePlane(1.0, 0.0, 3), kTol);
  for (int i = 0; i < 72; ++i) {
    const double tilt = (i - 36) * (M_PI / 72);  // the cube turned about the pivot edge by tilt
    const Vec3 pivot(0, 0.05, 0);
    Pose pose = Pose(Eigen::Translation3d(pivot)) * Pose(Eigen::AngleAxisd(tilt, Vec3(1, 0, 0))) *
                Pose(Eigen::Translation3d(-pivot));
    for (const Vec3 axis : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(1, 0.001, 0), Vec3(0, 0, 1)}) {
      expectSame(rotateBoth(cube, floor, pose, pivot, axis, 2 * M_PI), "tilt " + std::to_string(tilt));
      // lifted by less than the tolerance: a start in contact
      Pose lifted = Pose(Eigen::Translation3d(0, 0, 0.5 * kTol)) * pose;
      expectSame(rotateBoth(cube, floor, lifted, pivot, axis, 2 * M_PI), "lifted tilt " + std::to_string(tilt));
    }
  }
  // A contact a hair short of a full turn: the floor is met at 2 pi - 0.01.
  const Vec3 pivot(0, 0.05, 0);
  const Pose pose = Pose(Eigen::Translation3d(pivot)) * Pose(Eigen::AngleAxisd(0.01, Vec3(1, 0, 0))) *
                    Pose(Eigen::Translation3d(-pivot));
  const Both b = rotateBoth(cube, floor, pose, pivot, Vec3(1, 0, 0), 2 * M_PI);
  expectSame(b, "just short of a full turn");
  EXPECT_TRUE(b.kd.hit);
}

// The bound of a box holds every point of it, turned or not; the least turn never exceeds a turn that brings a point
// of one bound into the other's angles.
TEST(RotateClusters, BoxSpanHoldsItsPoints) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 c = 0.2 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 lo = 0.3 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 size = i % 7 == 0 ? Vec3(0, 0, 0) : 0.2 * Vec3(w(rng), w(rng), w(rng));  // points as well
    const geo::Box3<double> b{v3(lo), v3(lo + size)};
    const geo::CylinderSpan s = geo::boxSpan(v3(c), v3(axis), b, 0.0);
    for (int k = 0; k < 200; ++k) {
      const Vec3 p = lo + Vec3(w(rng) * size.x(), w(rng) * size.y(), w(rng) * size.z());
      const double h = (p - c).dot(axis), r = (p - c - h * axis).norm();
      const double e = 1e-12;
      ASSERT_TRUE(h >= s.h_lo - e && h <= s.h_hi + e && r >= s.r_lo - e && r <= s.r_hi + e) << "case " << i;
    }
    // and not vacuous: the heights are the box's support along the axis, the distances within one and a half diagonals
    const double diag = size.norm();
    EXPECT_LE(s.h_hi - s.h_lo, diag + 1e-12) << "case " << i;
    EXPECT_LE(s.r_hi - s.r_lo, 1.5 * diag + 1e-12) << "case " << i;
  }
}

// The fast arctangent stays within its declared slack, which the angular bounds and arcBox add.
TEST(RotateClusters, FastAtan2WithinItsSlack) {
  double worst = 0;
  for (int i = 0; i <= 400000; ++i) {
    const double t = -M_PI + 2 * M_PI * i / 400000.0;
    for (double r : {1e-9, 1.0, 1e6}) {
      const double fast = geo::atan2Fast(r * std::sin(t), r * std::cos(t));
      const double e = std::remainder(fast - std::atan2(std::sin(t), std::cos(t)), 2 * M_PI);
      worst = std::max(worst, std::abs(e));
    }
  }
  EXPECT_LT(worst, 0.5 * geo::kAngleSlack);
}

// spanReaches answers as cylinderSpan(...).overlaps does, without the square roots, for segments near and far.
TEST(RotateClusters, SpanReachesAgreesWithTheSpans) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int reached = 0, missed = 0;
  for (int i = 0; i < 20000; ++i) {
    const V3<double> a = v3(Vec3(u(rng), u(rng), u(rng)).normalized()), c = v3(0.2 * Vec3(u(rng), u(rng), u(rng)));
    const V3<double> p = v3(Vec3(u(rng), u(rng), u(rng))), q = p + 0.3 * v3(Vec3(u(rng), u(rng), u(rng)));
    const V3<double> p2 = v3(Vec3(u(rng), u(rng), u(rng))), q2 = p2 + 0.3 * v3(Vec3(u(rng), u(rng), u(rng)));
    const double tol = i % 3 == 0 ? 0.0 : 0.05 * (u(rng) + 1.0);
    const geo::CylinderSpan s = geo::cylinderSpan(p, q, c, a);
    const bool want = s.overlaps(geo::cylinderSpan(p2, q2, c, a), tol);
    ASSERT_EQ(geo::spanReaches(s, p2, q2, c, a, tol), want) << "case " << i;
    (want ? reached : missed)++;
  }
  EXPECT_GT(reached, 500);  // both answers are common, so neither branch goes untested
  EXPECT_GT(missed, 500);
}

// arcBox holds every point of the arc, for limits up to and past a full turn and circles in any orientation, and no
// more than the arc: an extreme outside the arc's sector is not taken in. Half the arcs start past 0 (a window of the
// rotation search), some past a half or a whole turn.
TEST(RotateClusters, ArcBoxHoldsTheArc) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0), lim(0.0, 7.0);
  for (int i = 0; i < 6000; ++i) {
    const Vec3 axis = i % 10 == 0 ? Vec3(0, 0, 1) : Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 p(u(rng), u(rng), u(rng)), centre = 0.3 * Vec3(u(rng), u(rng), u(rng));
    const geo::Circle<double> c = geo::circleOf(v3(p), v3(centre), v3(axis));
    const double limit = i % 7 == 0 ? 0.0 : lim(rng);
    const double from = i % 2 == 0 ? 0.0 : limit * 0.5 * (u(rng) + 1.0);
    // half the spans made to end at limit from another end, as a search's span follows its best angle
    geo::ArcSpan span = geo::arcSpan(from, i % 4 < 2 ? limit : from + (lim(rng) + 0.1));
    geo::followLimit(span, limit);
    const geo::Box3<double> b = geo::arcBox(c, span);
    geo::Box3<double> seen{c.at(from), c.at(from)};
    for (int s = 0; s <= 2000; ++s) {
      const V3<double> p = c.at(from + (limit - from) * s / 2000.0);
      geo::growBox(seen, p);
      const double e = 1e-12;
      ASSERT_TRUE(p.x >= b.lo.x - e && p.y >= b.lo.y - e && p.z >= b.lo.z - e && p.x <= b.hi.x + e &&
                  p.y <= b.hi.y + e && p.z <= b.hi.z + e)
          << "case " << i << " at " << from + (limit - from) * s / 2000.0 << " of [" << from << ", " << limit << "]";
    }
    // samples 7/2000 rad apart miss an extreme by at most r (1 - cos(step / 2)) < 4e-6 (r < 2.3)
    for (int k = 0; k < 3; ++k)
      ASSERT_TRUE(b.lo[k] >= seen.lo[k] - 4e-6 && b.hi[k] <= seen.hi[k] + 4e-6)
          << "case " << i << " axis " << k << " [" << from << ", " << limit << "]: " << b.lo[k] << " " << seen.lo[k]
          << " " << b.hi[k] << " " << seen.hi[k];
  }
}

// turnClusters drops a cluster only when its swept ball misses the box asked about: every vertex (and every point of
// every edge) whose sampled arc enters the box must reach a leaf, and on these cases most do not need to.
TEST(RotateClusters, TurnClustersKeepEveryPrimitiveThatEntersTheBox) {
  const MeshData m(makeCylinder(0.03, 0.1, 24), kTol);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0), lim(0.05, 2 * M_PI);
  size_t entering = 0, visited = 0, total = 0;
  for (int i = 0; i < 200; ++i) {
    const geo::Rigid<double> m2f = rigid(randomPose(rng, 0.1));
    const V3<double> c = v3(0.1 * Vec3(u(rng), u(rng), u(rng))), a = v3(Vec3(u(rng), u(rng), u(rng)).normalized());
    const V3<double> lo = v3(0.1 * Vec3(u(rng), u(rng), u(rng)));
    const geo::Box3<double> target{lo, lo + V3<double>{0.05, 0.05, 0.05}};
    const double best = lim(rng);
    const double from = i % 2 == 0 ? 0.0 : best * 0.5 * (u(rng) + 1.0);  // a window of the search
    auto inside = [&](V3<double> p) {
      return p.x >= target.lo.x && p.y >= target.lo.y && p.z >= target.lo.z && p.x <= target.hi.x &&
             p.y <= target.hi.y && p.z <= target.hi.z;
    };
    auto enters = [&](V3<double> p) {  // p in the moving frame
      const geo::Circle<double> k = geo::circleOf(m2f.apply(p), c, a);
      for (int s = 0; s <= 400; ++s)
        if (inside(k.at(from + (best - from) * s / 400.0))) return true;
      return false;
    };
    auto check = [&](const geo::BvhView& bvh, uint32_t count, auto&& points_of) {
      std::vector<char> seen(count, 0);
      geo::ArcSpan end = geo::arcSpan(from, best);
      geo::turnClusters(
          bvh, m2f, c, a, 0.0, end, best,
          [&](const geo::BvhNode&, const geo::SweptBall& b) { return geo::boxesOverlap(b.swept, target); },
          [&](const uint32_t* prims, uint32_t n) {
            for (uint32_t k = 0; k < n; ++k) seen[prims[k]] = 1;
          });
      for (uint32_t j = 0; j < count; ++j) {
        bool in = false;
        for (const V3<double>& p : points_of(j)) in = in || enters(p);
        entering += in;
        visited += seen[j];
        ++total;
        if (in) EXPECT_TRUE(seen[j]) << "case " << i << ": primitive " << j << " enters the box but was dropped";
      }
    };
    check(m.view().vertex_bvh, m.view().vertex_count,
          [&](uint32_t j) { return std::vector<V3<double>>{m.view().vertices[j]}; });
    check(m.view().edge_bvh, m.view().edge_count, [&](uint32_t j) {
      const geo::EdgeSeg<double>& e = m.view().edges[j];
      std::vector<V3<double>> pts;
      for (int s = 0; s <= 10; ++s) pts.push_back(e.p + (s / 10.0) * (e.q - e.p));
      return pts;
    });
  }
  EXPECT_GT(entering, total / 40) << "too few primitives enter the boxes for the check to mean anything";
  EXPECT_LT(visited, total / 2) << "the clusters should drop most primitives here";
}

}  // namespace
}  // namespace settle
