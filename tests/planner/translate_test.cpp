// Translation until first contact on cases with known answers, on every backend.
#include "backend_fixture.h"
#include "test_support.h"

namespace settle::test {
namespace {

class Translate : public BackendTest {};

TEST_P(Translate, CubeDroppedOnAPlaneStopsAtTheExactHeight) {
  const MeshId cube = backend_->addMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}));
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  const Motion r = translate(cube, plane, translation(0.1, -0.2, 0.3), {0, 0, -1});
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.amount, 0.3, 1e-12);
  // Turned about the vertical and dropped at a slant: the same height, a longer path.
  const Motion slant = translate(cube, plane, translation(0, 0, 0.3) * rotation(0.7, {0, 0, 1}), {1, 0, -1});
  ASSERT_TRUE(slant.hit);
  EXPECT_NEAR(slant.amount, 0.3 * std::sqrt(2.0), 1e-12);
}

TEST_P(Translate, NoContactReturnsNone) {
  const MeshId cube = backend_->addMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}));
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  const Motion up = translate(cube, plane, translation(0, 0, 0.3), {0, 0, 1}, 5.0);
  EXPECT_FALSE(up.hit);
  EXPECT_EQ(up.amount, 5.0);
  const Motion beside = translate(cube, plane, translation(3, 0, 0.3), {0, 0, -1});
  EXPECT_FALSE(beside.hit);
  const Motion short_drop = translate(cube, plane, translation(0, 0, 0.3), {0, 0, -1}, 0.2);
  EXPECT_FALSE(short_drop.hit);
}

// A box standing on one edge dropped crosswise onto a box lying on one edge: the ridges meet before any vertex touches
// a face, so only the edge-edge computation stops it at the true contact.
TEST_P(Translate, EdgeOnBoxOntoBoxStopsAtTheEdgeContact) {
  const double h = 0.05;
  const Mesh ridge_y = transformed(makeBox({-h, -0.2, -h}, {h, 0.2, h}), rotation(M_PI / 4, {0, 1, 0}));
  const Mesh ridge_x = transformed(makeBox({-0.2, -h, -h}, {0.2, h, h}), rotation(M_PI / 4, {1, 0, 0}));
  const MeshId fixed = backend_->addMesh(ridge_y);
  const MeshId moving = backend_->addMesh(ridge_x);
  const double apex = h * std::sqrt(2.0);  // both ridges stand this far from their centres
  const Motion r = translate(moving, fixed, translation(0, 0, 0.5), {0, 0, -1});
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.amount, 0.5 - 2 * apex, 1e-12);
  const Contacts c = contacts(moving, fixed, translation(0, 0, 0.5 - r.amount));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ContactKind::EdgeEdge);
  EXPECT_NEAR((c[0].point - Vec3(0, 0, apex)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(c[0].normal.z(), 1.0, 1e-9);
}

TEST_P(Translate, BoxOntoAPyramidApexIsAFaceVertexContact) {
  Mesh pyramid;
  pyramid.vertices = {{-0.1, -0.1, 0}, {0.1, -0.1, 0}, {0.1, 0.1, 0}, {-0.1, 0.1, 0}, {0, 0, 0.15}};
  pyramid.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  finalizeMesh(pyramid);
  const MeshId fixed = backend_->addMesh(pyramid);
  const MeshId moving = backend_->addMesh(makeBox({-0.3, -0.3, 0}, {0.3, 0.3, 0.05}));
  const Motion r = translate(moving, fixed, translation(0.01, 0.02, 0.4), {0, 0, -1});
  ASSERT_TRUE(r.hit);
  EXPECT_NEAR(r.amount, 0.25, 1e-12);
  const Contacts c = contacts(moving, fixed, translation(0.01, 0.02, 0.15));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, ContactKind::FaceVertex);
  EXPECT_NEAR((c[0].point - Vec3(0, 0, 0.15)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c[0].normal.z(), 1.0, 1e-12);
}

TEST_P(Translate, StartingInContact) {
  const MeshId cube = backend_->addMesh(makeBox({-0.05, -0.05, 0}, {0.05, 0.05, 0.1}));
  const MeshId plane = backend_->addMesh(makePlane(1.0));
  // Resting on the plane: pushed down it does not move; lifted or slid it is free.
  const Motion down = translate(cube, plane, Pose::Identity(), {0, 0, -1});
  ASSERT_TRUE(down.hit);
  EXPECT_EQ(down.amount, 0.0);
  EXPECT_FALSE(translate(cube, plane, Pose::Identity(), {0, 0, 1}, 1.0).hit);
  EXPECT_FALSE(translate(cube, plane, Pose::Identity(), {1, 0, 0}, 0.5).hit);
  // Slid sideways into a wall it stops at the wall, its floor contact notwithstanding.
  const MeshId wall = backend_->addMesh(makeBox({0.3, -1, -0.5}, {0.4, 1, 0.5}));
  const Motion slide = translate(cube, wall, Pose::Identity(), {1, 0, 0});
  ASSERT_TRUE(slide.hit);
  EXPECT_NEAR(slide.amount, 0.25, 1e-12);
}

SETTLE_BACKENDS(Translate);

}  // namespace
}  // namespace settle::test
