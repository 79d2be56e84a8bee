// The grasp shake test: a cube enveloped by a palm and two fingers holds in all six directions; with the fingers
// opened away, only one of them touching, no friction or no squeeze, it falls; a finger inside it is no error.
#include "physics/bullet_grasp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "settle/error.h"
#include "settle/shapes.h"

namespace settle::physics {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kHalf = 0.03;  // the cube is 6 cm wide, centred on the origin

Mesh cube() { return makeBox(Vec3::Constant(-kHalf), Vec3::Constant(kHalf)); }

/// A hand-made pincer in the object's frame: a palm plate under the cube (its top face at z = -kHalf) and two
/// finger plates hinged at the palm's edges about y (joints "left" and "right", positive opens), their inner faces
/// at x = -kHalf - left_gap and x = kHalf + right_gap when the joints are 0 (a negative gap: into the cube).
Gripper pincer(double left_gap = 0.0, double right_gap = 0.0) {
  Gripper g;
  g.name = "pincer";
  GripperLink palm{"palm", makeBox(Vec3(-0.05, -0.04, -kHalf - 0.01), Vec3(0.05, 0.04, -kHalf)), -1, {}};
  palm.mesh.name = "palm";
  const double t = 0.008;  // finger thickness
  // wider and taller than the cube: no finger edge lies on one of the cube's
  GripperLink left{"left", makeBox(Vec3(-t, -0.04, 0), Vec3(0, 0.04, 2 * kHalf + 0.01)), -1, {}};
  GripperLink right{"right", makeBox(Vec3(0, -0.04, 0), Vec3(t, 0.04, 2 * kHalf + 0.01)), -1, {}};
  left.mesh.name = "finger";
  right.mesh.name = "finger";
  g.links = {palm, left, right};
  GripperJoint lj;
  lj.name = "left";
  lj.type = JointType::Revolute;
  lj.parent = "palm";
  lj.child = "left";
  lj.origin = Eigen::Translation3d(-kHalf - left_gap, 0, -kHalf) * Pose::Identity();
  lj.axis = -Vec3::UnitY();  // positive turns the finger's top towards -x: open
  lj.lower = -0.5;
  lj.upper = 1.5;
  GripperJoint rj = lj;
  rj.name = "right";
  rj.child = "right";
  rj.origin = Eigen::Translation3d(kHalf + right_gap, 0, -kHalf) * Pose::Identity();
  rj.axis = Vec3::UnitY();  // positive turns the finger's top towards +x: open
  g.joints = {lj, rj};
  finalizeGripper(g);
  return g;
}

ShakeResult shakePincer(double left, double right, double left_gap = 0.0, double right_gap = 0.0,
                        const ShakeParams& params = {}) {
  const Gripper g = pincer(left_gap, right_gap);
  GraspShake shake(cube(), cube(), g, params);
  return shake.shake(jointValues(g, {{"left", left}, {"right", right}}), Pose::Identity());
}

std::string describe(const ShakeResult& r) {
  std::string s =
      "penetration " + std::to_string(1000 * r.penetration) + " mm, touching " + std::to_string(r.touching_links) + ";";
  for (int i = 0; i < kShakeDirections; ++i) {
    const ShakeRun& run = r.runs[size_t(i)];
    s += std::string(" ") + shakeDirectionName(i) + " " + std::to_string(100 * run.moved) + " cm" +
         (run.ejected ? " ejected" : "") + ",";
  }
  return s;
}

TEST(GraspShake, EnvelopedCubeHoldsInAllSixDirections) {
  ShakeParams gimpact;
  gimpact.shape = ObjectShape::GImpact;
  for (const ShakeParams& p : {ShakeParams{}, gimpact}) {
    const ShakeResult r = shakePincer(0, 0, 0, 0, p);
    EXPECT_TRUE(r.held) << describe(r);
    EXPECT_FALSE(r.ejected) << describe(r);
    EXPECT_EQ(r.touching_links, 3) << describe(r);
    for (const ShakeRun& run : r.runs) {
      EXPECT_LT(run.moved, 0.003) << describe(r);
      EXPECT_LT(run.turned, 2 * kDeg) << describe(r);
    }
  }
}

TEST(GraspShake, OpenFingersLetItFall) {
  const ShakeResult r = shakePincer(20 * kDeg, 20 * kDeg, 0.005, 0.005);
  EXPECT_FALSE(r.held) << describe(r);
  EXPECT_FALSE(r.ejected) << describe(r);
  EXPECT_GT(r.moved(), kShakeHoldDistance) << describe(r);
  EXPECT_EQ(r.touching_links, 1) << describe(r);  // the palm only
  // resting on the palm, gravity -z: that one holds; pulled up, away from the palm, it falls out
  EXPECT_TRUE(r.runs[5].held) << describe(r);
  EXPECT_FALSE(r.runs[4].held) << describe(r);
  EXPECT_GT(r.runs[4].moved, 0.05) << describe(r);
}

TEST(GraspShake, OneFingerAloneDoesNotHold) {
  const ShakeResult r = shakePincer(0, 20 * kDeg, 0.0, 0.005);
  EXPECT_FALSE(r.held) << describe(r);
  EXPECT_FALSE(r.ejected) << describe(r);
  EXPECT_GT(r.moved(), kShakeHoldDistance) << describe(r);
  // pulled up, away from the palm, only the left finger's friction could hold it, and nothing presses it there
  EXPECT_FALSE(r.runs[4].held) << describe(r);
  EXPECT_GT(r.runs[4].moved, 0.05) << describe(r);
  EXPECT_TRUE(r.runs[5].held) << describe(r);
}

TEST(GraspShake, PlannerToleranceOverlapStillHolds) {
  // links 10 micrometres into the cube on both sides, as a planner's contact tolerance allows
  const ShakeResult r = shakePincer(0, 0, -1e-5, -1e-5);
  EXPECT_TRUE(r.held) << describe(r);
  EXPECT_FALSE(r.ejected) << describe(r);
}

TEST(GraspShake, AFingerInsideTheObjectIsPenetratingNotHeldNorAnError) {
  // one finger 2 mm inside: left alone, Bullet would make it stick and call the grasp held
  for (const double depth : {0.002, 0.01}) {
    ShakeResult r;
    ASSERT_NO_THROW(r = shakePincer(0, 20 * kDeg, -depth, 0.005)) << depth;
    EXPECT_TRUE(r.penetrating) << depth << ": " << describe(r);
    EXPECT_FALSE(r.held) << depth << ": " << describe(r);
    EXPECT_GT(r.penetration, ShakeResult::penetrationLimit(ShakeParams{}.margin, ShakeParams{}.squeeze));
  }
}

TEST(GraspShake, WithoutFrictionOrWithoutSqueezeItSlipsAlongTheFingers) {
  // pulled up or sideways, along the finger pads, only friction on the squeezed pads holds the cube
  ShakeParams frictionless;
  frictionless.friction = 0;
  ShakeParams loose;
  loose.squeeze = 0;
  for (const ShakeParams& p : {frictionless, loose}) {
    const ShakeResult r = shakePincer(0, 0, 0, 0, p);
    EXPECT_FALSE(r.held) << describe(r);
    EXPECT_GT(r.runs[2].moved, 0.05) << describe(r);  // +y: out between the fingers
    EXPECT_GT(r.runs[3].moved, 0.05) << describe(r);  // -y
    EXPECT_TRUE(r.runs[5].held) << describe(r);       // -z: onto the palm
  }
  // and without friction nothing keeps it from sliding up and out either
  EXPECT_GT(shakePincer(0, 0, 0, 0, frictionless).runs[4].moved, 0.05);
}

TEST(GraspShake, BadInputIsAnError) {
  const Gripper g = pincer();
  ShakeParams p;
  p.seconds = 0;
  EXPECT_THROW(GraspShake(cube(), cube(), g, p), Error);
  GraspShake shake(cube(), cube(), g);
  JointValues v = jointValues(g, {});
  v[0] = std::nan("");
  EXPECT_THROW(shake.shake(v, Pose::Identity()), Error);
  Gripper empty = g;
  for (auto& l : empty.links) l.mesh = Mesh{};
  EXPECT_THROW(GraspShake(cube(), cube(), empty), Error);
}

}  // namespace
}  // namespace settle::physics
