// ODE as the second judge (physics/ode_check.h): what rests stays, what cannot rest falls, and a faceted can resting
// on a facet across two thin rods stays there (Bullet rolls it off: tests/bench/RESULTS.md, session 20).
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "physics/ode_check.h"
#include "settle/error.h"
#include "settle/mesh.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::physics {
namespace {

const Vec3 kDown(0, 0, -1);

TEST(OdeCheck, BoxRestingFlatHolds) {
  OdeScene scene(makeBox(Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.1)), makeBox(Vec3(-0.5, -0.5, -0.05), Vec3(0.5, 0.5, 0)));
  const HoldResult h = scene.hold(Pose::Identity(), kDown);
  EXPECT_TRUE(h.held);
  EXPECT_LT(h.moved, 0.0005);  // the 0.2 mm it was released above, and no more
  EXPECT_LT(h.turned, 0.2 * std::numbers::pi / 180);
}

TEST(OdeCheck, BoxOnItsEdgeFalls) {
  OdeScene scene(makeBox(Vec3(-0.05, -0.05, 0), Vec3(0.05, 0.05, 0.1)), makeBox(Vec3(-0.5, -0.5, -0.05), Vec3(0.5, 0.5, 0)));
  Pose edge = Pose::Identity();  // tilted 30 degrees onto its edge at x = -0.05
  edge.translate(Vec3(-0.05, 0, 0));
  edge.rotate(Eigen::AngleAxisd(-30 * std::numbers::pi / 180, Vec3::UnitY()));
  edge.translate(Vec3(0.05, 0, 0));
  const HoldResult h = scene.hold(edge, kDown);
  EXPECT_FALSE(h.held);
  // it falls back flat: about 30 degrees
  EXPECT_NEAR(h.turned * 180 / std::numbers::pi, 30, 3);
  EXPECT_GT(std::abs((h.final_pose.linear() * Vec3::UnitZ()).z()), std::cos(3 * std::numbers::pi / 180));
}

TEST(OdeCheck, FacetedCanStaysOnItsFacetAcrossTwoThinRods) {
  const double r = 0.002, radius = 0.033;
  std::vector<Mesh> rods;
  for (double x : {-0.03, 0.03}) {
    Pose p = Pose::Identity();
    p.translate(Vec3(x, 0.15, -r));
    p.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitX()));
    rods.push_back(transformed(makeCylinder(r, 0.3, 16), p));
  }
  for (int facets : {32, 48}) {
    OdeScene scene(makeCylinder(radius, 0.1, facets), test::merged(rods));
    // the can's axis along x across the rods, a facet down: its distance from the axis is r cos(pi / facets)
    Pose pose = Pose::Identity();
    pose.translate(Vec3(-0.05, 0, radius * std::cos(std::numbers::pi / facets)));
    pose.rotate(Eigen::AngleAxisd(std::numbers::pi / facets - std::numbers::pi / 2, Vec3::UnitX()));
    pose.rotate(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
    const HoldResult h = scene.hold(pose, kDown);
    EXPECT_TRUE(h.held) << facets;
    EXPECT_LT(h.moved, 0.001) << facets;
    EXPECT_LT(h.turned * 180 / std::numbers::pi, 0.5) << facets;
  }
}

TEST(OdeCheck, BadInputThrows) {
  const Mesh box = makeBox(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0.1));
  EXPECT_THROW(OdeScene(Mesh{}, box), Error);
  OdeParams slow;
  slow.hz = 10;
  EXPECT_THROW(OdeScene(box, box, slow), Error);
  OdeScene scene(box, makePlane(1.0));
  EXPECT_THROW(scene.hold(Pose::Identity(), Vec3::Zero()), Error);
  EXPECT_THROW(scene.hold(Pose::Identity(), kDown, 0), Error);
}

}  // namespace
}  // namespace settle::physics
