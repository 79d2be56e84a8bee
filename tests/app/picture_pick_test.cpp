// What a click on the picture picks: a contact point against points projected by hand, and the mesh under the
// pointer against a ray and boxes whose faces lie where the test puts them.
#include "viewer/picture_pick.h"

#include <gtest/gtest.h>

#include <memory>

#include "settle/shapes.h"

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

TEST(PickMesh, TheFirstMeshTheRayMeetsByName) {
  const render::Camera cam = front();
  const PictureRay centre = rayThrough(cam, 200, 100, 100, 50);
  EXPECT_LT((centre.origin - Vec3(0, -1, 0)).norm(), 0.02) << "from the eye (at the near plane)";
  EXPECT_LT((centre.direction - Vec3(0, 1, 0)).norm(), 1e-9) << "toward the target";
  const PictureRay left = rayThrough(cam, 200, 100, 10, 50);
  EXPECT_LT(left.direction.x(), -0.1);
  EXPECT_NEAR(left.direction.norm(), 1, 1e-12);

  // a 2 cm cube at the origin, an area slab behind it, and a link 4 cm in front of it, off to the right
  auto box = [](Vec3 lo, Vec3 hi) { return std::make_shared<const Mesh>(makeBox(lo, hi)); };
  render::SceneContent c;
  c.object = render::PlacedMesh{box({-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01})};
  Pose behind = Pose::Identity();
  behind.translation() = Vec3(0, 0.3, 0);
  c.area = render::PlacedMesh{box({-1, 0, -1}, {1, 0.01, 1}), behind};
  Pose in_front = Pose::Identity();
  in_front.translation() = Vec3(0.05, -0.04, 0);
  c.gripper.push_back({box({-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01}), in_front, "finger_tip"});

  const auto object = pickMesh(c, centre);
  ASSERT_TRUE(object);
  EXPECT_EQ(object->what, "object");
  EXPECT_NEAR(object->point.y(), -0.01, 1e-9) << "the face toward the eye";
  EXPECT_NEAR(object->distance, (object->point - centre.origin).norm(), 1e-9);
  const Eigen::Vector3d tip = cam.project(Vec3(0.05, -0.05, 0), 200, 100);
  const auto link = pickMesh(c, rayThrough(cam, 200, 100, tip.x(), tip.y()));
  ASSERT_TRUE(link);
  EXPECT_EQ(link->what, "link finger_tip");
  EXPECT_NEAR(link->point.y(), -0.05, 1e-9) << "the link's face, moved by its pose";
  const auto area = pickMesh(c, rayThrough(cam, 200, 100, 20, 20));
  ASSERT_TRUE(area);
  EXPECT_EQ(area->what, "area");
  EXPECT_NEAR(area->point.y(), 0.3, 1e-9);
  c.area.reset();
  EXPECT_FALSE(pickMesh(c, rayThrough(cam, 200, 100, 20, 20))) << "nothing there";
}

}  // namespace
}  // namespace settle::viewer
