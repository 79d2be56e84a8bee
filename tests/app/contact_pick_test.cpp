// pickPoint: the contact a click on the picture picks, against points projected by hand.
#include "viewer/contact_pick.h"

#include <gtest/gtest.h>

namespace settle::viewer {
namespace {

// A 200 x 100 picture from 1 m in front of the origin (-Y), Z up: the origin at its centre pixel (100, 50).
render::Camera front() {
  render::Camera c;
  c.eye = Vec3(0, -1, 0), c.target = Vec3::Zero(), c.up = Vec3::UnitZ();
  return c;
}

TEST(PickPoint, TheNearestWithinTheRadiusAndInFront) {
  const render::Camera cam = front();
  const Vec3 right(0.1, 0, 0), behind(0, 0.5, 0);  // right: to the right of the centre; behind: on the same ray
  const Eigen::Vector3d r = cam.project(right, 200, 100);
  ASSERT_GT(r.x(), 110);  // far enough apart for the radius below
  const std::vector<Vec3> points = {behind, Vec3::Zero(), right};
  EXPECT_EQ(pickPoint(points, cam, 200, 100, 100, 50, 8), 1) << "the origin, in front of the point behind it";
  EXPECT_EQ(pickPoint(points, cam, 200, 100, 102, 49, 8), 1) << "a few pixels off";
  EXPECT_EQ(pickPoint(points, cam, 200, 100, r.x() - 1, r.y(), 8), 2);
  EXPECT_EQ(pickPoint(points, cam, 200, 100, 100, 70, 8), -1) << "20 pixels below every point";
  EXPECT_EQ(pickPoint(points, cam, 200, 100, 100, 70, 25), 1) << "a wider radius reaches it";
  EXPECT_EQ(pickPoint({Vec3(0, -2, 0)}, cam, 200, 100, 100, 50, 8), -1) << "behind the eye";
  EXPECT_EQ(pickPoint({}, cam, 200, 100, 100, 50, 8), -1);
}

}  // namespace
}  // namespace settle::viewer
