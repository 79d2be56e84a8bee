// The gripper model: tree checks, forward kinematics against hand-computed poses, mimic couplings, limits, the
// hand description, and the project's own hand.
#include "settle/gripper.h"

#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "settle/asset_gripper.h"
#include "settle/error.h"
#include "test_support.h"

namespace settle::test {
namespace {

constexpr double kPi = std::numbers::pi;

Pose translation(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, z);
  return p;
}

GripperJoint joint(const std::string& name, JointType type, const std::string& parent, const std::string& child,
                   const Pose& origin, const Vec3& axis = Vec3::UnitZ(), double lower = -kPi, double upper = kPi) {
  GripperJoint j;
  j.name = name;
  j.type = type;
  j.parent = parent;
  j.child = child;
  j.origin = origin;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  return j;
}

GripperLink link(const std::string& name) {
  GripperLink l;
  l.name = name;
  return l;
}

/// base -j1 (z, at x = 1)-> a -j2 (y, 0.5 up)-> b -j3 (fixed, 0.2 up)-> tip
Gripper chain() {
  Gripper g;
  g.name = "chain";
  for (const char* n : {"base", "a", "b", "tip"}) g.links.push_back(link(n));
  g.joints.push_back(joint("j1", JointType::Revolute, "base", "a", translation(1, 0, 0)));
  g.joints.push_back(joint("j2", JointType::Revolute, "a", "b", translation(0, 0, 0.5), Vec3::UnitY()));
  g.joints.push_back(joint("j3", JointType::Fixed, "b", "tip", translation(0, 0, 0.2)));
  return g;
}

TEST(Gripper, TreeIsDerived) {
  Gripper g = chain();
  finalizeGripper(g);
  EXPECT_EQ(g.links[static_cast<size_t>(g.root)].name, "base");
  EXPECT_EQ(g.joint_order.size(), 3u);
  const std::vector<int> moved = movedLinks(g, jointIndex(g, "j2"));
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(g.links[static_cast<size_t>(moved[0])].name, "b");
  EXPECT_EQ(g.links[static_cast<size_t>(moved[1])].name, "tip");
  EXPECT_EQ(movedLinks(g, jointIndex(g, "j1")).size(), 3u);
  EXPECT_EQ(findJoint(g, "nope"), -1);
  EXPECT_THROW(jointIndex(g, "nope"), Error);
}

TEST(Gripper, ForwardKinematicsMatchesHandComputedPoses) {
  Gripper g = chain();
  finalizeGripper(g);
  JointValues q = zeroValues(g);
  setJoint(g, q, "j1", kPi / 2);
  setJoint(g, q, "j2", kPi / 2);
  const std::vector<Pose> poses = linkPoses(g, q, translation(0, 0, 1));
  // a: at (1, 0, 1) turned a quarter about z; b: 0.5 up a's z, then turned a quarter about a's y;
  // tip: 0.2 along b's z, which is a's x, which is the world's y
  expectNear(poses[static_cast<size_t>(linkIndex(g, "a"))].translation(), Vec3(1, 0, 1), 1e-12);
  expectNear(poses[static_cast<size_t>(linkIndex(g, "b"))].translation(), Vec3(1, 0, 1.5), 1e-12);
  expectNear(poses[static_cast<size_t>(linkIndex(g, "tip"))].translation(), Vec3(1, 0.2, 1.5), 1e-12);
  Mat3 rb;  // Rz(90) * Ry(90): b's x is the world's -z, its y the world's -x, its z the world's y
  rb << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  expectNear(poses[static_cast<size_t>(linkIndex(g, "b"))].linear(), rb, 1e-12);
  const JointAxis axis = jointAxis(g, jointIndex(g, "j2"), poses);
  expectNear(axis.point, Vec3(1, 0, 1.5), 1e-12);
  expectNear(axis.direction, Vec3(-1, 0, 0), 1e-12);
}

TEST(Gripper, TurningAJointTurnsItsSubtreeAboutItsAxis) {
  Gripper g = makeSettleHand();
  JointValues q = openValues(g, "spherical");
  const double t = 0.3;
  for (const Finger& f : g.hand.fingers)
    for (int j : f.closing_joints) {
      const std::vector<Pose> before = linkPoses(g, q);
      const JointAxis axis = jointAxis(g, j, before);
      JointValues turned = q;
      turned[static_cast<size_t>(j)] += t;
      const std::vector<Pose> after = linkPoses(g, turned);
      const Pose rotation =
          Eigen::Translation3d(axis.point) * Eigen::AngleAxisd(t, axis.direction) * Eigen::Translation3d(-axis.point);
      for (int l : movedLinks(g, j))
        expectNear((rotation * before[static_cast<size_t>(l)]).matrix(), after[static_cast<size_t>(l)].matrix(), 1e-12);
    }
}

TEST(Gripper, MimicJointsMoveTogether) {
  Gripper g = chain();
  g.links.push_back(link("c"));
  g.joints.push_back(joint("j4", JointType::Revolute, "base", "c", translation(-1, 0, 0), Vec3::UnitZ(), -1, 1));
  g.joints.back().mimic = Mimic{"j1", -2.0, 0.1};
  finalizeGripper(g);
  const int j1 = jointIndex(g, "j1"), j4 = jointIndex(g, "j4");
  EXPECT_EQ(g.joints[static_cast<size_t>(j4)].master, j1);
  ASSERT_EQ(g.joints[static_cast<size_t>(j1)].followers.size(), 1u);
  // j4 = -2 j1 + 0.1 within [-1, 1] cuts j1's [-pi, pi] down to [-0.45, 0.55]
  const auto [lo, hi] = jointRange(g, j1);
  EXPECT_NEAR(lo, -0.45, 1e-12);
  EXPECT_NEAR(hi, 0.55, 1e-12);
  JointValues q = zeroValues(g);
  EXPECT_NEAR(q[static_cast<size_t>(j4)], 0.1, 1e-12);
  setJoint(g, q, j1, 0.3);
  EXPECT_NEAR(q[static_cast<size_t>(j4)], -0.5, 1e-12);
  // the follower's pose comes from its master, whatever its own entry says
  q[static_cast<size_t>(j4)] = 42.0;
  const Pose c = linkPoses(g, q)[static_cast<size_t>(linkIndex(g, "c"))];
  expectNear(c.linear(), Eigen::AngleAxisd(-0.5, Vec3::UnitZ()).toRotationMatrix(), 1e-12);
  applyMimic(g, q);
  EXPECT_NEAR(q[static_cast<size_t>(j4)], -0.5, 1e-12);
  // setting the follower sets the master
  setJoint(g, q, j4, 0.5);
  EXPECT_NEAR(q[static_cast<size_t>(j1)], -0.2, 1e-12);
  EXPECT_NEAR(q[static_cast<size_t>(j4)], 0.5, 1e-12);
}

TEST(Gripper, LimitsClamp) {
  Gripper g = chain();
  g.joints[1].lower = -0.5;
  g.joints[1].upper = 1.0;
  finalizeGripper(g);
  JointValues q = zeroValues(g);
  EXPECT_DOUBLE_EQ(setJoint(g, q, "j2", 2.0), 1.0);
  EXPECT_DOUBLE_EQ(setJoint(g, q, "j2", -3.0), -0.5);
  EXPECT_DOUBLE_EQ(setJoint(g, q, "j3", 1.0), 0.0);  // fixed
  q[1] = 7.0;
  clampToLimits(g, q);
  EXPECT_DOUBLE_EQ(q[1], 1.0);
  EXPECT_THROW(setJoint(g, q, "j2", std::nan("")), Error);
  EXPECT_THROW(linkPoses(g, JointValues(2, 0.0)), Error);
}

TEST(Gripper, PrismaticJointsSlide) {
  Gripper g = chain();
  g.joints[1].type = JointType::Prismatic;
  g.joints[1].axis = Vec3(0, 0, 2);  // made unit
  g.joints[1].lower = 0;
  g.joints[1].upper = 0.1;
  finalizeGripper(g);
  JointValues q = zeroValues(g);
  setJoint(g, q, "j2", 0.05);
  expectNear(linkPoses(g, q)[static_cast<size_t>(linkIndex(g, "tip"))].translation(), Vec3(1, 0, 0.75), 1e-12);
}

TEST(Gripper, ContinuousJointsHaveNoLimits) {
  Gripper g = chain();
  g.joints[0].type = JointType::Continuous;
  finalizeGripper(g);
  JointValues q = zeroValues(g);
  EXPECT_DOUBLE_EQ(setJoint(g, q, "j1", 10.0), 10.0);
}

void expectError(Gripper g, const std::string& part) {
  try {
    finalizeGripper(g);
    ADD_FAILURE() << "no error; expected one saying " << part;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Gripper, BadTreesAreClearErrors) {
  {
    Gripper g = chain();  // a and b turn around each other, away from the root
    g.links.push_back(link("x"));
    g.links.push_back(link("y"));
    g.joints.push_back(joint("xy", JointType::Fixed, "x", "y", Pose::Identity()));
    g.joints.push_back(joint("yx", JointType::Fixed, "y", "x", Pose::Identity()));
    expectError(g, "loop");
  }
  {
    Gripper g = chain();
    g.joints.push_back(joint("again", JointType::Fixed, "base", "b", Pose::Identity()));
    expectError(g, "link 'b' has two parents");
  }
  {
    Gripper g = chain();
    g.links.push_back(link("loose"));
    expectError(g, "two root links");
  }
  {
    Gripper g = chain();
    g.joints[0].mimic = Mimic{"ghost", 1, 0};
    expectError(g, "mimics unknown joint 'ghost'");
  }
  {
    Gripper g = chain();
    g.joints[0].mimic = Mimic{"j2", 1, 0};
    g.joints[1].mimic = Mimic{"j1", 1, 0};
    expectError(g, "mimic loop");
  }
  {
    Gripper g = chain();
    g.joints[0].lower = 1;
    g.joints[0].upper = 0;
    expectError(g, "above the upper limit");
  }
  {
    Gripper g = chain();
    g.joints[0].parent = "nowhere";
    expectError(g, "unknown parent link 'nowhere'");
  }
  {
    Gripper g = chain();
    g.joints[1].axis = Vec3::Zero();
    expectError(g, "axis is zero");
  }
}

Gripper handed() {
  Gripper g = chain();
  Finger f;
  f.name = "only";
  f.positioning = {"j1"};
  f.closing = {"j2"};
  g.hand.fingers.push_back(f);
  g.hand.presets.push_back({"wide", {{"j1", 0.5}}});
  g.hand.opening["j2"] = -0.25;
  return g;
}

TEST(Gripper, HandIsChecked) {
  {
    Gripper g = handed();
    finalizeGripper(g);
    ASSERT_EQ(g.hand.fingers[0].closing_joints.size(), 1u);
    const JointValues open = openValues(g, "wide");
    EXPECT_DOUBLE_EQ(open[static_cast<size_t>(jointIndex(g, "j1"))], 0.5);
    EXPECT_DOUBLE_EQ(open[static_cast<size_t>(jointIndex(g, "j2"))], -0.25);
    EXPECT_THROW(openValues(g, "narrow"), Error);
  }
  {
    Gripper g = handed();
    g.hand.fingers[0].closing = {"nope"};
    expectError(g, "finger 'only': unknown joint 'nope'");
  }
  {
    Gripper g = handed();
    g.hand.fingers[0].closing = {"j3"};
    expectError(g, "closing joint 'j3' is fixed");
  }
  {
    Gripper g = handed();
    g.hand.fingers[0].positioning = {};
    g.hand.fingers[0].closing = {"j2", "j1"};
    expectError(g, "from the palm outwards");
  }
  {
    Gripper g = handed();
    g.hand.fingers[0].positioning = {};
    g.hand.fingers[0].fixed = true;
    g.hand.presets.clear();
    expectError(g, "joint 'j1' moves it");
  }
  {
    Gripper g = handed();
    g.hand.presets[0].joints = {{"j1", 9.0}};
    expectError(g, "outside its range");
  }
  {
    Gripper g = handed();
    g.hand.presets[0].joints = {{"j2", 0.0}};
    expectError(g, "does not position a finger");
  }
  {
    Gripper g = handed();
    g.hand.opening = {{"j1", 0.0}};
    expectError(g, "is not a closing joint");
  }
  {
    Gripper g = handed();  // a finger that closes towards lower values opens, by default, to its upper limit
    g.hand.opening.clear();
    g.hand.fingers[0].closing_sign = {-1};
    finalizeGripper(g);
    EXPECT_DOUBLE_EQ(openValues(g)[static_cast<size_t>(jointIndex(g, "j2"))], kPi);
    g.hand.fingers[0].closing_sign = {};
    finalizeGripper(g);
    EXPECT_EQ(g.hand.fingers[0].closing_sign, std::vector<int>{1});
    EXPECT_DOUBLE_EQ(openValues(g)[static_cast<size_t>(jointIndex(g, "j2"))], -kPi);
    g.hand.fingers[0].closing_sign = {1, 1};
    expectError(g, "2 closing signs for 1 closing joints");
  }
}

TEST(Gripper, PalmFromNsa) {
  const Pose p = palmFromNsa(Vec3(0, 0, 0.1), Vec3::Zero(), Vec3(2, 0, 0), Vec3(0, 0, 1));
  expectNear(p.linear().col(0), Vec3(0, -1, 0), 1e-15);  // normal = sliding x approach
  expectNear(p.translation(), Vec3(0, 0, 0.1), 1e-15);
  EXPECT_THROW(palmFromNsa(Vec3::Zero(), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)), Error);  // left-handed
  EXPECT_THROW(palmFromNsa(Vec3::Zero(), Vec3::Zero(), Vec3(1, 0, 1), Vec3(0, 0, 1)), Error);   // not orthogonal
  EXPECT_THROW(palmFromNsa(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3(0, 0, 1)), Error);
}

TEST(SettleHand, ThreeFingersOneFixedClosedMeshes) {
  const Gripper g = makeSettleHand();
  EXPECT_EQ(g.links.size(), 10u);
  EXPECT_EQ(g.joints.size(), 9u);
  ASSERT_EQ(g.hand.fingers.size(), 3u);
  int fixed = 0;
  for (const Finger& f : g.hand.fingers) {
    fixed += f.fixed;
    EXPECT_EQ(f.closing.size(), 2u) << f.name;
    EXPECT_EQ(f.positioning.size(), f.fixed ? 0u : 1u) << f.name;
  }
  EXPECT_EQ(fixed, 1);
  for (const GripperLink& l : g.links) {
    EXPECT_TRUE(l.mesh.stats.watertight) << l.name;
    EXPECT_LT(l.mesh.triangles.size(), 200u) << l.name;
  }
  expectNear(g.hand.palm.linear().col(2), Vec3(0, 0, 1), 1e-15);
}

TEST(SettleHand, KnucklesMoveSymmetrically) {
  const Gripper g = makeSettleHand();
  for (const HandPreset& p : g.hand.presets) {
    const JointValues q = openValues(g, p.name);
    const double k = p.joints.at("finger_1_knuckle_joint");
    EXPECT_DOUBLE_EQ(q[static_cast<size_t>(jointIndex(g, "finger_2_knuckle_joint"))], k) << p.name;
    const std::vector<Pose> poses = linkPoses(g, q);
    const Vec3 a = poses[static_cast<size_t>(linkIndex(g, "finger_1_distal"))].translation();
    const Vec3 b = poses[static_cast<size_t>(linkIndex(g, "finger_2_distal"))].translation();
    expectNear(a, Vec3(b.x(), -b.y(), b.z()), 1e-12);  // mirror images in y = 0
  }
}

TEST(SettleHand, PositiveAnglesClose) {
  const Gripper g = makeSettleHand();
  // the tips' horizontal direction of motion when the proximal joint closes, per preset
  auto closing = [&](const std::string& preset, const std::string& finger) {
    JointValues q = openValues(g, preset);
    setJoint(g, q, finger + "_proximal_joint", 0.0);
    const Vec3 before = linkPoses(g, q)[static_cast<size_t>(linkIndex(g, finger + "_distal"))].translation();
    setJoint(g, q, finger + "_proximal_joint", 0.1);
    const Vec3 d = linkPoses(g, q)[static_cast<size_t>(linkIndex(g, finger + "_distal"))].translation() - before;
    return Vec3(d.x(), d.y(), 0).normalized();
  };
  expectNear(closing("cylindrical", "thumb"), Vec3(1, 0, 0), 1e-9);
  expectNear(closing("cylindrical", "finger_1"), Vec3(-1, 0, 0), 1e-9);
  expectNear(closing("parallel", "finger_1"), Vec3(0, -1, 0), 1e-9);  // the two face each other
  expectNear(closing("parallel", "finger_2"), Vec3(0, 1, 0), 1e-9);
  const Vec3 f1 = closing("spherical", "finger_1"), f2 = closing("spherical", "finger_2"),
             t = closing("spherical", "thumb");
  EXPECT_NEAR(f1.dot(t), -0.5, 1e-9);  // three directions a third of a turn apart
  EXPECT_NEAR(f2.dot(t), -0.5, 1e-9);
}

TEST(SettleHand, OpenHandIsOneMesh) {
  const Gripper g = makeSettleHand();
  const Mesh m = posedMesh(g, linkPoses(g, openValues(g, "cylindrical")));
  EXPECT_GT(m.triangles.size(), 500u);
  EXPECT_GT(m.bounds.sizes().z(), 0.2);
}

}  // namespace
}  // namespace settle::test
