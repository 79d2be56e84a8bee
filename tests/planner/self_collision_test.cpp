// Links of a hand crossing each other: two fingers hinged on a palm that close until they pass through each other,
// and a cover plate on one finger that overlaps the palm in the model itself.
#include "self_collision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "settle/shapes.h"

namespace settle::detail {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-6;

GripperJoint hinge(const std::string& name, const std::string& parent, const std::string& child, double x,
                   const Vec3& axis) {
  GripperJoint j;
  j.name = name;
  j.type = JointType::Revolute;
  j.parent = parent;
  j.child = child;
  j.origin = Eigen::Translation3d(x, 0, 0) * Pose::Identity();
  j.axis = axis;
  j.lower = -0.2;
  j.upper = 2.0;
  return j;
}

/// A palm plate (z in [-0.01, 0]) and two 10 cm fingers 6 cm apart, hinged at its edges about y: positive values
/// turn each finger's top towards the other, and from about 15 degrees each the two cross. A cover plate fixed to
/// the left finger sinks into the palm.
Gripper twoFingers() {
  Gripper g;
  g.name = "two_fingers";
  const double t = 0.008;
  g.links = {{"palm", makeBox(Vec3(-0.05, -0.02, -0.01), Vec3(0.05, 0.02, 0)), -1, {}},
             {"left", makeBox(Vec3(-t, -0.02, 0.002), Vec3(0, 0.02, 0.1)), -1, {}},
             {"right", makeBox(Vec3(0, -0.02, 0.002), Vec3(t, 0.02, 0.1)), -1, {}},
             {"cover", makeBox(Vec3(-0.004, -0.01, -0.005), Vec3(0.004, 0.01, 0.004)), -1, {}}};
  GripperJoint cover;
  cover.name = "cover";
  cover.parent = "left";
  cover.child = "cover";
  g.joints = {hinge("left", "palm", "left", -0.03, Vec3::UnitY()), hinge("right", "palm", "right", 0.03, -Vec3::UnitY()),
              cover};
  finalizeGripper(g);
  return g;
}

std::vector<Pose> posed(const Gripper& g, double left, double right) {
  return linkPoses(g, jointValues(g, {{"left", left}, {"right", right}}), Pose::Identity());
}

TEST(SelfCollision, PairsLeaveOutJointsAndOverlapsOfTheModel) {
  const Gripper g = twoFingers();
  const LinkPairs pairs = selfCollisionPairs(g, {}, kTol);
  const auto has = [&](const char* a, const char* b) {
    const int i = linkIndex(g, a), j = linkIndex(g, b);
    return std::count(pairs.begin(), pairs.end(), std::pair{std::min(i, j), std::max(i, j)}) > 0;
  };
  EXPECT_TRUE(has("left", "right"));
  EXPECT_TRUE(has("right", "cover"));
  EXPECT_FALSE(has("palm", "left"));   // joined by a joint
  EXPECT_FALSE(has("left", "cover"));  // joined by a fixed joint
  EXPECT_FALSE(has("palm", "cover"));  // they cross with the hand open: the model's own overlap
  EXPECT_EQ(pairs.size(), 2u);
}

TEST(SelfCollision, FingersClosedThroughEachOtherCross) {
  const Gripper g = twoFingers();
  const LinkPairs pairs = selfCollisionPairs(g, {}, kTol);
  EXPECT_EQ(crossingLinks(g, posed(g, 0, 0), pairs, kTol), std::pair(-1, -1));
  EXPECT_EQ(crossingLinks(g, posed(g, 10 * kDeg, 10 * kDeg), pairs, kTol), std::pair(-1, -1));  // tops 2.5 cm apart
  const std::pair crossed(linkIndex(g, "left"), linkIndex(g, "right"));
  EXPECT_EQ(crossingLinks(g, posed(g, 45 * kDeg, 45 * kDeg), pairs, kTol), crossed);
  EXPECT_EQ(crossingLinks(g, posed(g, 80 * kDeg, 10 * kDeg), pairs, kTol), crossed);  // one closed across
}

}  // namespace
}  // namespace settle::detail
