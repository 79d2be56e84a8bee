// The Bullet check: resting poses hold, poses that are not resting fall, dropped objects settle, and the object's
// shape keeps its cavities (not its convex hull).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "physics/bullet_check.h"
#include "settle/asset_shapes.h"
#include "settle/error.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Vec3 kDown(0, 0, -1);

/// A 1 m slab whose top face is z = 0.
Mesh floorSlab() { return makeBox(Vec3(-0.5, -0.5, -0.05), Vec3(0.5, 0.5, 0)); }

/// A 10 cm cube standing on z = 0 in its own frame.
Mesh cube() { return makeBox(Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.1)); }

/// A box whose every face is a grid of n x n squares (two triangles each): many contacts at once, as a scan has.
Mesh gridBox(const Vec3& lo, const Vec3& hi, int n) {
  Mesh m;
  m.name = "grid box";
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t base = uint32_t(m.vertices.size());
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
          Vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / n;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / n;
          m.vertices.push_back(p);
        }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const uint32_t a = base + uint32_t(i * (n + 1) + j), b = a + uint32_t(n + 1), c = b + 1, d = a + 1;
          if (side) m.triangles.insert(m.triangles.end(), {{a, b, c}, {a, c, d}});
          else m.triangles.insert(m.triangles.end(), {{a, c, b}, {a, d, c}});
        }
    }
  finalizeMesh(m, 1e-6);
  return m;
}

Mesh merged(const Mesh& a, const Mesh& b) {
  Mesh m = a;
  const uint32_t base = uint32_t(m.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) m.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  m.name = "merged";
  finalizeMesh(m);
  return m;
}

TEST(MassProperties, BoxMatchesClosedForm) {
  const Mesh box = makeBox(Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.3));
  const MassProperties mp = massProperties(box);
  EXPECT_TRUE(mp.from_volume);
  EXPECT_NEAR(mp.volume, 0.006, 1e-12);
  test::expectNear(mp.centroid, Vec3(0.05, 0.1, 0.15), 1e-12);
  const Vec3 expected((0.04 + 0.09) / 12, (0.01 + 0.09) / 12, (0.01 + 0.04) / 12);  // 1 kg
  test::expectNear(mp.inertia, Mat3(expected.asDiagonal()), 1e-12);
}

TEST(MassProperties, OpenMeshFallsBackToTheBoundingBox) {
  const MassProperties mp = massProperties(makePlane(0.5, 0.0, 2));
  EXPECT_FALSE(mp.from_volume);
  EXPECT_GT(mp.inertia.diagonal().minCoeff(), 0);
}

TEST(BulletCheck, BoxRestingFlatHolds) {
  const HoldResult r = holdsInBullet(cube(), floorSlab(), Pose::Identity(), kDown, 1.0);
  EXPECT_TRUE(r.held);
  // released 2 margins up, where the margins touch: the judge's rest must be within half a millimetre of
  // the meshes' (margins of 0.5 mm made a rack's 4 mm wires touch as 6 mm ones)
  EXPECT_LT(r.moved, 0.0005);
  EXPECT_LT(r.turned, 1 * kDeg);
}

TEST(BulletCheck, BoxOnAPlaneUnderOtherGravityHolds) {
  // the same, with the world turned: the area is the slab on its side, gravity along -x
  Pose turn = Pose::Identity();
  turn.linear() = Eigen::AngleAxisd(0.5 * std::numbers::pi, Vec3::UnitY()).toRotationMatrix();  // +z -> +x
  const Mesh area = transformed(floorSlab(), turn);
  const HoldResult r = holdsInBullet(cube(), area, turn, Vec3(-1, 0, 0), 1.0);
  EXPECT_TRUE(r.held) << "moved " << r.moved << " turned " << r.turned;
}

TEST(BulletCheck, StaticFrictionHoldsInEveryDirectionOfTheContactPlane) {
  // A cube on a slope gentler than friction (0.6, each body given its square root: 31 degrees) does not creep,
  // whichever way the slope falls.
  for (double azimuth : {0.0, 30.0, 60.0, 90.0}) {
    const Vec3 downhill(std::cos(azimuth * kDeg), std::sin(azimuth * kDeg), 0);
    const Vec3 g = std::cos(20 * kDeg) * kDown + std::sin(20 * kDeg) * downhill;
    const HoldResult r = holdsInBullet(cube(), floorSlab(), Pose::Identity(), g, 1.0);
    EXPECT_LT(r.moved, 0.002) << "slope falling at " << azimuth << " degrees";
    EXPECT_LT(r.turned, 1 * kDeg) << "slope falling at " << azimuth << " degrees";
  }
  // Steeper than friction, it slides.
  const Vec3 steep = std::cos(40 * kDeg) * kDown + std::sin(40 * kDeg) * Vec3(std::cos(0.5), std::sin(0.5), 0);
  EXPECT_GT(holdsInBullet(cube(), floorSlab(), Pose::Identity(), steep, 1.0).moved, 0.05);
}

TEST(BulletCheck, ManyContactsSlideAsCoulombSays) {
  // A 972-triangle cube (as the judge's simplified objects: hundreds of pieces in contact) on a slab tessellated to
  // 2 cm squares. Bullet's own solver left friction on contacts whose load had moved to others, and the cube stayed
  // on a 50-degree slope; the normals of contacts with the pieces' inner faces pushed it back uphill (bullet_area.h,
  // coulomb_solver.h). With mu = 0.6, on 35 degrees it slides g (sin - mu cos) t^2 / 2 = 0.405 m in 1 s.
  const Mesh cube = gridBox(Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.1), 9);
  const Mesh slab = gridBox(Vec3(-0.5, -0.5, -0.05), Vec3(0.5, 0.5, 0), 50);
  ASSERT_EQ(cube.triangles.size(), 972u);
  BulletParams params;
  params.triangles = 0;
  BulletScene scene(cube, slab, params);
  auto slope = [](double degrees) { return std::cos(degrees * kDeg) * kDown + std::sin(degrees * kDeg) * Vec3::UnitX(); };
  const double expected = 0.5 * 9.81 * (std::sin(35 * kDeg) - 0.6 * std::cos(35 * kDeg));
  EXPECT_NEAR(scene.hold(Pose::Identity(), slope(35), 1.0).moved, expected, 0.1 * expected);
  const HoldResult gentle = scene.hold(Pose::Identity(), slope(25), 1.0);
  EXPECT_LT(gentle.moved, 0.002);
  EXPECT_LT(gentle.turned, 1 * kDeg);
}

TEST(BulletCheck, BoxOnItsEdgeFalls) {
  // tilted 30 degrees about its bottom edge at x = -0.05: resting on that edge, the centre of mass outside it
  Pose tilt = Pose::Identity();
  tilt.translate(Vec3(-0.05, 0, 0));
  tilt.rotate(Eigen::AngleAxisd(-30 * kDeg, Vec3::UnitY()));
  tilt.translate(Vec3(0.05, 0, 0));
  ASSERT_NEAR((tilt * Vec3(-0.05, 0, 0)).z(), 0, 1e-12);   // the edge on the floor
  ASSERT_GT((tilt * Vec3(0.05, 0, 0)).z(), 0.04);         // the opposite bottom edge lifted
  const HoldResult r = holdsInBullet(cube(), floorSlab(), tilt, kDown, 1.0);
  EXPECT_FALSE(r.held);
  EXPECT_GT(r.turned, 20 * kDeg);  // it fell back onto its face
  // it ends on a face: one of the cube's axes is vertical again
  EXPECT_GT((r.final_pose.linear().transpose() * Vec3::UnitZ()).cwiseAbs().maxCoeff(), std::cos(5 * kDeg));
}

TEST(BulletCheck, DroppedBoxSettlesFlat) {
  Pose drop = Pose::Identity();
  drop.translation() = Vec3(0.1, -0.05, 0.05);
  drop.rotate(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
  const SettleResult r = settleInBullet(cube(), floorSlab(), drop, kDown, 5.0);
  EXPECT_TRUE(r.rested);
  EXPECT_GT(r.simulated_s, 0.1);  // a fall of 5 cm takes 0.1 s, then 0.25 s still
  EXPECT_LT(r.simulated_s, 2.0);
  EXPECT_GT(r.wall_ms, 0);
  // on the floor: 0.2 mm up by the margins, and 0.15 mm more since the pieces find contacts 5 mm out (bullet_shapes)
  EXPECT_NEAR(r.final_pose.translation().z(), 0, 0.0004);
  EXPECT_GT((r.final_pose.linear() * Vec3::UnitZ()).z(), std::cos(2 * kDeg));
  test::expectNear(r.final_pose.translation().head<2>(), drop.translation().head<2>(), 0.01);
}

TEST(BulletCheck, ObjectOffTheAreaDoesNotRest) {
  Pose off = Pose::Identity();
  off.translation() = Vec3(2, 0, 0.1);
  const SettleResult r = settleInBullet(cube(), floorSlab(), off, kDown, 5.0);
  EXPECT_FALSE(r.rested);
  EXPECT_LT(r.simulated_s, 1.0);  // stopped once it fell below the area
}

TEST(BulletCheck, CavitiesAreKeptNotTheConvexHull) {
  // an upside-down bin dropped over a post: it falls over the post onto its rim; a convex hull would sit on the post
  const Mesh area = merged(floorSlab(), makeBox(Vec3(-0.01, -0.01, 0), Vec3(0.01, 0.01, 0.05)));
  const Mesh bin = makeBin(0.2, 0.2, 0.1, 0.01);
  Pose flip = Pose::Identity();
  flip.translation() = Vec3(0, 0, 0.17);
  flip.rotate(Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()));  // rim down at z = 0.07
  ASSERT_NEAR((flip * Vec3(0.1, 0.1, 0.1)).z(), 0.07, 1e-12);
  for (ObjectShape shape : {ObjectShape::Tetrahedra, ObjectShape::GImpact}) {
    BulletParams params;
    params.shape = shape;
    const SettleResult r = settleInBullet(bin, area, flip, kDown, 5.0, params);
    // GImpact's triangle-against-triangle contacts keep jittering (why tetrahedra are the default); it lands all the same
    if (shape == ObjectShape::Tetrahedra) EXPECT_TRUE(r.rested);
    EXPECT_NEAR((r.final_pose * Vec3(0.1, 0.1, 0.1)).z(), 0.0, 0.003) << int(shape);  // the rim on the floor
  }
  // and a mug stands on its floor, not on a hull: upright it holds
  const Mesh mug = makeMug();
  EXPECT_TRUE(holdsInBullet(mug, floorSlab(), Pose::Identity(), kDown, 1.0).held);
}

TEST(BulletCheck, BadInputThrows) {
  EXPECT_THROW(holdsInBullet(cube(), floorSlab(), Pose::Identity(), Vec3::Zero(), 1.0), Error);
  EXPECT_THROW(holdsInBullet(cube(), floorSlab(), Pose::Identity(), kDown, -1.0), Error);
  BulletParams slow;
  slow.hz = 10;
  EXPECT_THROW(BulletScene(cube(), floorSlab(), slow), Error);
}

}  // namespace
}  // namespace settle::physics
