// Rotation until first contact on cases with known answers, on every backend.
#include "backend_fixture.h"
#include "test_support.h"

namespace settle::test {
namespace {

class Rotate : public BackendTest {};

// A cube standing on one bottom edge, tilted 30 degrees: turning about that edge brings a face down after 30 degrees
// one way and 60 degrees the other.
TEST_P(Rotate, TiltedCubeTurnsAboutItsLowestEdgeUntilAFaceLands) {
  const double a = 0.1;
  const MeshId cube = backend_->addMesh(makeBox({0, 0, 0}, {a, a, a}));
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  // The edge along x through the origin is the pivot; tilt by 30 degrees about it.
  const Pose tilted = rotation(M_PI / 6, {1, 0, 0});
  const Motion back = rotate(cube, plane, tilted, {0, 0, 0}, {-1, 0, 0});
  ASSERT_TRUE(back.hit);
  EXPECT_NEAR(back.amount, M_PI / 6, 1e-12);
  const Motion over = rotate(cube, plane, tilted, {0, 0, 0}, {1, 0, 0});
  ASSERT_TRUE(over.hit);
  EXPECT_NEAR(over.amount, M_PI / 3, 1e-12);
  // After the turn the bottom face lies on the plane: four vertex-face contacts.
  const Contacts c = contacts(cube, plane, rotation(-back.amount, {1, 0, 0}) * tilted);
  EXPECT_EQ(c.size(), 4u);
  for (const Contact& k : c) {
    EXPECT_EQ(k.kind, ContactKind::VertexFace);
    EXPECT_NEAR(k.point.z(), 0.0, 1e-12);
    EXPECT_NEAR(k.normal.z(), 1.0, 1e-12);
  }
}

// Resting flat, tipped about a bottom edge: the contacts on the pivot do not stop it, those that lift do not either,
// and it turns until its side face lands (90 degrees); the other sense drives it into the plane and it does not move.
TEST_P(Rotate, CubeRestingOnAPlaneTipsOverItsEdge) {
  const double a = 0.1;
  const MeshId cube = backend_->addMesh(makeBox({-a / 2, -a / 2, 0}, {a / 2, a / 2, a}));
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  const Vec3 pivot(0, a / 2, 0);
  const Motion tip = rotate(cube, plane, Pose::Identity(), pivot, {-1, 0, 0});
  ASSERT_TRUE(tip.hit);
  EXPECT_NEAR(tip.amount, M_PI / 2, 1e-12);
  const Motion pushed = rotate(cube, plane, Pose::Identity(), pivot, {1, 0, 0});
  ASSERT_TRUE(pushed.hit);
  EXPECT_EQ(pushed.amount, 0.0);
  // Spinning about the vertical leaves every contact where it is: nothing to stop it.
  EXPECT_FALSE(rotate(cube, plane, Pose::Identity(), {0, 0, 0}, {0, 0, 1}, 2 * M_PI).hit);
}

TEST_P(Rotate, NoContactWithinTheLimit) {
  const MeshId cube = backend_->addMesh(makeBox({-0.05, -0.05, 0.5}, {0.05, 0.05, 0.6}));
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  const Motion r = rotate(cube, plane, Pose::Identity(), {0, 0, 0.55}, {1, 0, 0}, M_PI);
  EXPECT_FALSE(r.hit);
  EXPECT_EQ(r.amount, M_PI);
}

// A bar swinging down about a horizontal axis onto a ridge lying crosswise: an edge-edge contact ends the turn.
TEST_P(Rotate, SwingingBarMeetsARidgeEdgeFirst) {
  const double h = 0.01;
  const MeshId ridge = backend_->addMesh(
      transformed(makeBox({-h, -0.5, -h}, {h, 0.5, h}), Pose(Eigen::Translation3d(0, 0, -h * std::sqrt(2.0))) *
                                                         rotation(M_PI / 4, {0, 1, 0})));
  // A bar along x whose lowest ridge, after the turn, crosses the fixed ridge; it hangs off an axis along x at z = 0.05.
  const Mesh bar = transformed(makeBox({-0.2, -h, -h}, {0.2, h, h}), rotation(M_PI / 4, {1, 0, 0}));
  const MeshId moving = backend_->addMesh(bar);
  const double apex = h * std::sqrt(2.0);
  // Start with the bar's centre 0.1 to the side (+y) at the axis height; its lowest edge then hangs apex below it.
  const Pose start = translation(0, 0.1, 0.05);
  const Motion r = rotate(moving, ridge, start, {0, 0, 0.05}, {-1, 0, 0});
  ASSERT_TRUE(r.hit);
  const Pose after = Pose(Eigen::AngleAxisd(r.amount, Vec3(-1, 0, 0))) * translation(0, 0, -0.05);
  const Contacts c = contacts(moving, ridge, translation(0, 0, 0.05) * after * start);
  ASSERT_FALSE(c.empty());
  bool edge_edge = false;
  for (const Contact& k : c) edge_edge |= k.kind == ContactKind::EdgeEdge;
  EXPECT_TRUE(edge_edge);
  // The bar's lowest ridge sits at (0.1, -apex) from the axis in (y, z): it reaches z = 0 where
  // 0.1 sin t + apex cos t = 0.05.
  const double radius = std::hypot(0.1, apex);
  EXPECT_NEAR(r.amount, std::asin(0.05 / radius) - std::atan2(apex, 0.1), 1e-12);
}

SETTLE_BACKENDS(Rotate);

}  // namespace
}  // namespace settle::test
