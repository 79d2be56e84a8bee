// Grippers from URDF: small hand-written URDFs in a temporary folder, the real SDH and Robotiq models from the test
// data, and the project's own hand in assets/.
#include "settle/io/gripper_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "settle/asset_gripper.h"
#include "settle/error.h"
#include "settle/io/hand_io.h"
#include "settle/io/mesh_io.h"
#include "settle/shapes.h"
#include "test_support.h"

namespace settle::test {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

void writeBox(const fs::path& path) {
  fs::create_directories(path.parent_path());
  saveMesh(makeBox(Vec3(0, 0, 0), Vec3(1, 1, 1)), path.string());
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

/// Collects warnings instead of printing them.
struct Warnings {
  std::vector<std::string> lines;
  WarningHandler handler() {
    return [this](const std::string& s) { lines.push_back(s); };
  }
};

class GripperIo : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = freshTempDir("settle_gripper_io"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

const char* kTwoLinks = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="base">
    <collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.2 0.1"/></geometry></collision>
    <collision><origin xyz="0 0 0.2"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
  <link name="arm">
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.01" length="0.1"/></geometry></visual>
  </link>
  <link name="other"/>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.1" rpy="0 0 1.5707963267948966"/>
    <parent link="base"/><child link="arm"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="twin" type="revolute">
    <origin xyz="0 0.1 0.1"/>
    <parent link="base"/><child link="other"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
    <mimic joint="shoulder" multiplier="-1" offset="0"/>
  </joint>
</robot>
)";

TEST_F(GripperIo, PrimitivesJointsAndMimic) {
  write(dir_ / "two.urdf", kTwoLinks);
  const Gripper g = loadGripper(dir_ / "two.urdf");
  EXPECT_EQ(g.name, "two");
  EXPECT_EQ(g.links[static_cast<size_t>(g.root)].name, "base");
  ASSERT_EQ(g.joints.size(), 2u);
  const GripperLink& base = g.links[static_cast<size_t>(linkIndex(g, "base"))];
  // two collision elements merged: a box from z = 0 to 0.1 and a sphere about z = 0.2
  EXPECT_NEAR(base.mesh.bounds.min().z(), 0.0, 1e-12);
  EXPECT_NEAR(base.mesh.bounds.max().z(), 0.22, 1e-12);
  EXPECT_NEAR(base.mesh.bounds.max().y(), 0.1, 1e-12);
  // no collision: the visual cylinder, centred on the link origin
  const GripperLink& arm = g.links[static_cast<size_t>(linkIndex(g, "arm"))];
  EXPECT_NEAR(arm.mesh.bounds.min().z(), -0.05, 1e-12);
  EXPECT_TRUE(arm.mesh.stats.watertight);
  EXPECT_TRUE(g.links[static_cast<size_t>(linkIndex(g, "other"))].mesh.vertices.empty());
  const GripperJoint& s = g.joints[static_cast<size_t>(jointIndex(g, "shoulder"))];
  EXPECT_EQ(s.type, JointType::Revolute);
  EXPECT_DOUBLE_EQ(s.lower, -1.0);
  EXPECT_DOUBLE_EQ(s.upper, 1.0);
  // the arm at shoulder = 0.5: turned a quarter about z, then 0.5 about its own x (the world's y)
  JointValues q = zeroValues(g);
  setJoint(g, q, "shoulder", 0.5);
  EXPECT_DOUBLE_EQ(q[static_cast<size_t>(jointIndex(g, "twin"))], -0.5);
  const std::vector<Pose> poses = linkPoses(g, q);
  const Pose arm_pose = poses[static_cast<size_t>(linkIndex(g, "arm"))];
  expectNear(arm_pose.translation(), Vec3(0, 0, 0.1), 1e-12);
  expectNear(arm_pose * Vec3(0, 0, 1), Vec3(std::sin(0.5), 0, 0.1 + std::cos(0.5)), 1e-12);
  const Pose other = poses[static_cast<size_t>(linkIndex(g, "other"))];
  expectNear(other * Vec3(0, 0, 1), Vec3(0, 0.1 + std::sin(0.5), 0.1 + std::cos(0.5)), 1e-12);
  EXPECT_TRUE(g.hand.empty());
}

TEST_F(GripperIo, LoopAndTwoParentsAreClearErrors) {
  write(dir_ / "loop.urdf", R"(<robot name="loop"><link name="a"/><link name="b"/>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)");
  std::string e = errorOf([&] { loadGripper(dir_ / "loop.urdf"); });
  EXPECT_NE(e.find("loop.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("loop"), std::string::npos) << e;
  write(dir_ / "parents.urdf", R"(<robot name="parents"><link name="r"/><link name="a"/><link name="b"/>
    <joint name="ra" type="fixed"><parent link="r"/><child link="a"/></joint>
    <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="ba" type="fixed"><parent link="b"/><child link="a"/></joint></robot>)");
  e = errorOf([&] { loadGripper(dir_ / "parents.urdf"); });
  EXPECT_NE(e.find("parents.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("link 'a' has two parents"), std::string::npos) << e;
  write(dir_ / "bad.urdf", "<robot name=\"bad\"><link name=\"a\"></robot>");
  e = errorOf([&] { loadGripper(dir_ / "bad.urdf"); });
  EXPECT_NE(e.find("bad.urdf: not a valid URDF"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  e = errorOf([&] { loadGripper(dir_ / "absent.urdf"); });
  EXPECT_NE(e.find("absent.urdf: no such file"), std::string::npos) << e;
}

TEST_F(GripperIo, MissingMeshNamesTheLinkAndThePath) {
  write(dir_ / "robot.urdf", R"(<robot name="r"><link name="palm"><collision><geometry>
      <mesh filename="meshes/palm.stl"/></geometry></collision></link></robot>)");
  const std::string e = errorOf([&] { loadGripper(dir_ / "robot.urdf"); });
  EXPECT_NE(e.find("link 'palm'"), std::string::npos) << e;
  EXPECT_NE(e.find((dir_ / "meshes" / "palm.stl").string()), std::string::npos) << e;
  // a file that is there but not a mesh
  write(dir_ / "meshes" / "palm.stl", "this is not a mesh");
  const std::string unreadable = errorOf([&] { loadGripper(dir_ / "robot.urdf"); });
  EXPECT_NE(unreadable.find("link 'palm'"), std::string::npos) << unreadable;
  EXPECT_NE(unreadable.find("palm.stl"), std::string::npos) << unreadable;
}

TEST_F(GripperIo, MissingVisualIsAWarningAndScaleApplies) {
  writeBox(dir_ / "pkg" / "m" / "box.obj");
  write(dir_ / "pkg" / "urdf" / "robot.urdf", R"(<robot name="r"><link name="palm">
      <visual><geometry><mesh filename="package://pkg/m/gone.dae"/></geometry></visual>
      <collision><geometry><mesh filename="package://pkg/m/box.obj" scale="0.1 0.2 -0.3"/></geometry></collision>
    </link></robot>)");
  Warnings w;
  const Gripper g = loadGripper(dir_ / "pkg" / "urdf" / "robot.urdf", {}, w.handler());
  ASSERT_EQ(w.lines.size(), 1u);
  EXPECT_NE(w.lines[0].find("palm"), std::string::npos) << w.lines[0];
  EXPECT_NE(w.lines[0].find("gone.dae"), std::string::npos) << w.lines[0];
  const Mesh& m = g.links[0].mesh;
  expectNear(m.bounds.min(), Vec3(0, 0, -0.3), 1e-12);
  expectNear(m.bounds.max(), Vec3(0.1, 0.2, 0), 1e-12);
  EXPECT_TRUE(m.stats.watertight);
  EXPECT_EQ(m.stats.flipped_faces, 0u);  // the mirror kept outside outside
}

TEST_F(GripperIo, PackagePathsResolve) {
  writeBox(dir_ / "elsewhere" / "pkg" / "m" / "box.obj");
  const fs::path urdf = dir_ / "robot" / "robot.urdf";
  write(urdf, "<robot name=\"r\"><link name=\"a\"/></robot>");
  EXPECT_THROW(resolveMeshUri("package://pkg/m/box.obj", urdf), Error);
  const char* old = std::getenv("ROS_PACKAGE_PATH");
  const std::string saved = old ? old : "";
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (dir_ / "elsewhere").string()).c_str(), 1);
  EXPECT_EQ(resolveMeshUri("package://pkg/m/box.obj", urdf), dir_ / "elsewhere" / "pkg" / "m" / "box.obj");
  ::setenv("ROS_PACKAGE_PATH", (dir_ / "elsewhere" / "pkg").string().c_str(), 1);  // the package folder itself
  EXPECT_EQ(resolveMeshUri("package://pkg/m/box.obj", urdf), dir_ / "elsewhere" / "pkg" / "m" / "box.obj");
  if (old)
    ::setenv("ROS_PACKAGE_PATH", saved.c_str(), 1);
  else
    ::unsetenv("ROS_PACKAGE_PATH");
  const fs::path box = dir_ / "elsewhere" / "pkg" / "m" / "box.obj";
  EXPECT_EQ(resolveMeshUri("file://" + box.string(), urdf), box);
  EXPECT_EQ(resolveMeshUri("../elsewhere/pkg/m/box.obj", urdf), box);
  const std::string e = errorOf([&] { resolveMeshUri("package://nothere/x.stl", urdf); });
  EXPECT_NE(e.find("nothere"), std::string::npos) << e;
}

TEST_F(GripperIo, HandFileErrors) {
  write(dir_ / "two.urdf", kTwoLinks);
  const std::string good = R"({"schema": "settle.hand/1",
    "palm": {"origin": [0, 0, 0.1], "sliding": [1, 0, 0], "approach": [0, 0, 1]},
    "fingers": [{"name": "arm", "positioning": [], "closing": ["shoulder"]}],
    "opening": {"shoulder": -0.5}})";
  write(dir_ / "two.hand.json", good);
  const Gripper g = loadGripper(dir_ / "two.urdf");  // found beside the URDF
  ASSERT_EQ(g.hand.fingers.size(), 1u);
  EXPECT_EQ(g.hand.source, (dir_ / "two.hand.json").string());
  EXPECT_DOUBLE_EQ(openValues(g)[static_cast<size_t>(jointIndex(g, "shoulder"))], -0.5);
  // what handJson writes reads back the same
  Gripper copy = loadGripper(dir_ / "two.urdf", fs::path{}, [](const std::string&) {});
  copy.hand.fingers[0].closing_sign = {-1};
  finalizeGripper(copy);
  saveHand(copy, dir_ / "copy.hand.json");
  const Gripper again = loadGripper(dir_ / "two.urdf", dir_ / "copy.hand.json");
  EXPECT_EQ(again.hand.fingers[0].closing_sign, std::vector<int>{-1});
  expectNear(again.hand.palm.matrix(), g.hand.palm.matrix(), 1e-15);
  EXPECT_EQ(again.hand.opening, g.hand.opening);
  auto fails = [&](const std::string& text) {
    write(dir_ / "bad.hand.json", text);
    return errorOf([&] { loadGripper(dir_ / "two.urdf", dir_ / "bad.hand.json"); });
  };
  std::string e = fails(R"({"schema": "settle.hand/1", "palm": {"sliding": [1, 0, 0], "approach": [0, 0, 1]},
    "fingers": [{"name": "arm", "closing": ["elbow"]}]})");
  EXPECT_NE(e.find("bad.hand.json"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown joint 'elbow'"), std::string::npos) << e;
  e = fails(R"({"schema": "settle.hand/2"})");
  EXPECT_NE(e.find("schema"), std::string::npos) << e;
  e = fails(R"({"schema": "settle.hand/1", "palm": {"approach": [0, 0, 1], "sliding": [1, 0, 0]},
    "fingers": [{"name": "arm", "closing": ["shoulder"], "fingernail": 1}]})");
  EXPECT_NE(e.find("fingers[0].fingernail: unknown key"), std::string::npos) << e;
  e = fails(R"({"schema": "settle.hand/1", "palm": {"approach": [0, 0, 1], "sliding": [0, 1, 1]},
    "fingers": [{"name": "arm", "closing": ["shoulder"]}]})");
  EXPECT_NE(e.find("orthogonal"), std::string::npos) << e;
  e = fails(R"({"schema": "settle.hand/1", "palm": {"approach": [0, 0, 1], "normal": "up"},
    "fingers": [{"name": "arm", "closing": ["shoulder"]}]})");
  EXPECT_NE(e.find("palm.normal: expected an array of 3 numbers"), std::string::npos) << e;
  EXPECT_EQ(e.find("bad.hand.json"), e.rfind("bad.hand.json")) << "the file named once: " << e;
  e = fails(R"({"schema": "settle.hand/1", "palm": {"link": "arm", "approach": [0, 0, 1], "sliding": [1, 0, 0]},
    "fingers": [{"name": "arm", "closing": ["shoulder"]}]})");
  EXPECT_NE(e.find("not rigidly attached"), std::string::npos) << e;
  e = fails("{ not json");
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
  e = errorOf([&] { loadGripper(dir_ / "two.urdf", dir_ / "nothere.hand.json"); });
  EXPECT_NE(e.find("nothere.hand.json: no such file"), std::string::npos) << e;
}

TEST_F(GripperIo, SaveAndLoadTheSettleHand) {
  const Gripper made = makeSettleHand();
  const fs::path urdf = dir_ / "settle_hand" / "settle_hand.urdf";
  saveGripper(made, urdf);
  EXPECT_TRUE(fs::exists(dir_ / "settle_hand" / "meshes" / "proximal.obj"));
  EXPECT_TRUE(fs::exists(dir_ / "settle_hand" / "settle_hand.hand.json"));
  const Gripper g = loadGripper(urdf);
  ASSERT_EQ(g.links.size(), made.links.size());
  ASSERT_EQ(g.joints.size(), made.joints.size());
  ASSERT_EQ(g.hand.fingers.size(), 3u);
  for (const char* preset : {"cylindrical", "spherical", "parallel"}) {
    const std::vector<Pose> a = linkPoses(made, openValues(made, preset));
    const std::vector<Pose> b = linkPoses(g, openValues(g, preset));
    for (size_t i = 0; i < made.links.size(); ++i) {
      const int j = linkIndex(g, made.links[i].name);
      expectNear(a[i].matrix(), b[static_cast<size_t>(j)].matrix(), 1e-12);
      EXPECT_EQ(made.links[i].mesh.triangles.size(), g.links[static_cast<size_t>(j)].mesh.triangles.size());
    }
  }
  expectNear(g.hand.palm.matrix(), made.hand.palm.matrix(), 1e-15);
}

TEST_F(GripperIo, SaveKeepsOriginsAndPrimitives) {
  Gripper g;
  g.name = "odd & <named>";
  for (const char* n : {"base", "a", "b", "c"}) {
    GripperLink l;
    l.name = n;
    g.links.push_back(l);
  }
  g.links[0].mesh = makeSphere(0.05, 6, 8);
  g.links[0].mesh.name = "ball";
  const Eigen::Quaterniond turns[3] = {Eigen::Quaterniond(0.3, -0.5, 0.7, 0.2).normalized(),
                                       Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Vec3::UnitY())),  // gimbal lock
                                       Eigen::Quaterniond(Eigen::AngleAxisd(-kPi / 2, Vec3(1, 1, 0).normalized()))};
  const char* names[3] = {"a", "b", "c"};
  for (int i = 0; i < 3; ++i) {
    GripperJoint j;
    j.name = std::string("j") + names[i];
    j.type = i == 2 ? JointType::Prismatic : JointType::Revolute;
    j.parent = i == 0 ? "base" : names[i - 1];
    j.child = names[i];
    j.origin = Eigen::Translation3d(0.1 * i, -0.02, 0.3) * turns[i];
    j.axis = Vec3(1, 2, 3).normalized();
    j.lower = -0.5;
    j.upper = 0.25;
    g.joints.push_back(j);
  }
  g.joints[1].mimic = Mimic{"ja", 0.5, 0.1};
  finalizeGripper(g);
  saveGripper(g, dir_ / "odd.urdf");
  const Gripper back = loadGripper(dir_ / "odd.urdf");
  EXPECT_EQ(back.name, g.name);
  JointValues q = zeroValues(g), qb = zeroValues(back);
  setJoint(g, q, "ja", 0.2);
  setJoint(g, q, "jc", 0.1);
  setJoint(back, qb, "ja", 0.2);
  setJoint(back, qb, "jc", 0.1);
  const std::vector<Pose> a = linkPoses(g, q), b = linkPoses(back, qb);
  for (size_t i = 0; i < g.links.size(); ++i)
    expectNear(a[i].matrix(), b[static_cast<size_t>(linkIndex(back, g.links[i].name))].matrix(), 1e-12);
  EXPECT_EQ(back.links[static_cast<size_t>(back.root)].mesh.triangles.size(), g.links[0].mesh.triangles.size());
  EXPECT_TRUE(fs::exists(dir_ / "meshes" / "ball.obj"));
}

TEST(GripperAssets, TheProjectsHandLoads) {
  const fs::path urdf = fs::path(SETTLE_SOURCE_DIR) / "assets" / "grippers" / "settle_hand" / "settle_hand.urdf";
  if (!fs::exists(urdf)) GTEST_SKIP() << urdf << " is absent; run settle assets";
  Warnings w;
  const Gripper g = loadGripper(urdf, {}, w.handler());
  EXPECT_TRUE(w.lines.empty());
  ASSERT_EQ(g.hand.fingers.size(), 3u);
  int fixed = 0;
  for (const Finger& f : g.hand.fingers) fixed += f.fixed;
  EXPECT_EQ(fixed, 1);
  for (const GripperLink& l : g.links) EXPECT_TRUE(l.mesh.stats.watertight) << l.name;
  const Gripper made = makeSettleHand();  // the committed files are what the code makes
  const std::vector<Pose> a = linkPoses(made, openValues(made, "spherical"));
  const std::vector<Pose> b = linkPoses(g, openValues(g, "spherical"));
  for (size_t i = 0; i < made.links.size(); ++i)
    expectNear(a[i].matrix(), b[static_cast<size_t>(linkIndex(g, made.links[i].name))].matrix(), 1e-12);
}

fs::path sdh() { return dataDir() / "grippers" / "schunk_description" / "urdf" / "sdh.urdf"; }
fs::path robotiq() {
  return dataDir() / "grippers" / "robotiq_3f_gripper_visualization" / "cfg" / "robotiq-3f-gripper_articulated.urdf";
}
fs::path hand(const std::string& name) {
  return fs::path(SETTLE_SOURCE_DIR) / "assets" / "grippers" / "hands" / (name + ".hand.json");
}

std::string parentOf(const Gripper& g, const std::string& link) {
  const int j = g.links[static_cast<size_t>(linkIndex(g, link))].parent_joint;
  return j < 0 ? "" : g.joints[static_cast<size_t>(j)].parent;
}

TEST(GripperData, SchunkSdh) {
  SETTLE_REQUIRE_DATA();
  Warnings w;
  const Gripper g = loadGripper(sdh(), hand("schunk_sdh"), w.handler());
  EXPECT_TRUE(w.lines.empty());
  EXPECT_EQ(g.name, "schunk_sdh");
  EXPECT_EQ(g.links[static_cast<size_t>(g.root)].name, "sdh_palm_link");
  EXPECT_EQ(g.links.size(), 12u);
  EXPECT_EQ(g.joints.size(), 11u);
  int revolute = 0, mimic = 0;
  for (const GripperJoint& j : g.joints) {
    revolute += j.type == JointType::Revolute;
    mimic += j.mimic.has_value();
  }
  EXPECT_EQ(revolute, 8);  // seven degrees of freedom: finger_21 mimics the knuckle
  EXPECT_EQ(mimic, 1);
  for (const auto& [child, parent] :
       std::vector<std::pair<std::string, std::string>>{{"sdh_finger_11_link", "sdh_palm_link"},
                                                        {"sdh_finger_12_link", "sdh_finger_11_link"},
                                                        {"sdh_finger_13_link", "sdh_finger_12_link"},
                                                        {"sdh_finger_23_link", "sdh_finger_22_link"},
                                                        {"sdh_thumb_1_link", "sdh_palm_link"},
                                                        {"sdh_thumb_3_link", "sdh_thumb_2_link"}})
    EXPECT_EQ(parentOf(g, child), parent) << child;
  const GripperJoint& twin = g.joints[static_cast<size_t>(jointIndex(g, "sdh_finger_21_joint"))];
  EXPECT_EQ(g.joints[static_cast<size_t>(twin.master)].name, "sdh_knuckle_joint");
  for (const GripperLink& l : g.links)
    if (l.name != "sdh_grasp_link" && l.name != "sdh_tip_link") EXPECT_FALSE(l.mesh.triangles.empty()) << l.name;
  // the finger chains, palm outwards
  ASSERT_EQ(g.hand.fingers.size(), 3u);
  for (const Finger& f : g.hand.fingers) {
    EXPECT_EQ(f.closing.size(), 2u) << f.name;
    if (f.fixed) EXPECT_EQ(f.closing[0], "sdh_thumb_2_joint");
  }
  // the knuckle and its mimic turn together, mirrored about y = 0
  JointValues q = openValues(g, "spherical");
  EXPECT_NEAR(q[static_cast<size_t>(jointIndex(g, "sdh_knuckle_joint"))], kPi / 3, 1e-12);
  EXPECT_NEAR(q[static_cast<size_t>(jointIndex(g, "sdh_finger_21_joint"))], kPi / 3, 1e-12);
  const std::vector<Pose> poses = linkPoses(g, q);
  const Vec3 a = poses[static_cast<size_t>(linkIndex(g, "sdh_finger_13_link"))].translation();
  const Vec3 b = poses[static_cast<size_t>(linkIndex(g, "sdh_finger_23_link"))].translation();
  expectNear(a, Vec3(b.x(), -b.y(), b.z()), 1e-9);
}

TEST(GripperData, RobotiqThreeFinger) {
  SETTLE_REQUIRE_DATA();
  Warnings w;
  const Gripper g = loadGripper(robotiq(), hand("robotiq_3f"), w.handler());
  // every visual mesh is referenced as .STL but exists only as .dae: one warning, not an error
  ASSERT_EQ(w.lines.size(), 1u);
  EXPECT_NE(w.lines[0].find("visual"), std::string::npos) << w.lines[0];
  EXPECT_NE(w.lines[0].find(".STL"), std::string::npos) << w.lines[0];
  EXPECT_EQ(g.links[static_cast<size_t>(g.root)].name, "palm");
  EXPECT_EQ(g.links.size(), 13u);
  EXPECT_EQ(g.joints.size(), 12u);
  int revolute = 0;
  for (const GripperJoint& j : g.joints) revolute += j.type == JointType::Revolute;
  EXPECT_EQ(revolute, 11);
  for (const char* f : {"finger_1", "finger_2", "finger_middle"}) {
    const std::string s = f;
    EXPECT_EQ(parentOf(g, s + "_link_0"), "palm");
    EXPECT_EQ(parentOf(g, s + "_link_1"), s + "_link_0");
    EXPECT_EQ(parentOf(g, s + "_link_2"), s + "_link_1");
    EXPECT_EQ(parentOf(g, s + "_link_3"), s + "_link_2");
  }
  for (const GripperLink& l : g.links) EXPECT_FALSE(l.mesh.triangles.empty()) << l.name;
  ASSERT_EQ(g.hand.fingers.size(), 3u);
  int fixed = 0;
  for (const Finger& f : g.hand.fingers) {
    fixed += f.fixed;
    EXPECT_EQ(f.closing.size(), 3u) << f.name;
  }
  EXPECT_EQ(fixed, 1);
}

// The bundled hand file for a URDF with none beside it: the one whose "robot" is the URDF's robot name; files that
// are not hand files, or are hand files for another robot, are passed over.
TEST_F(GripperIo, HandFileForFindsTheOneWrittenForTheRobot) {
  write(dir_ / "hands" / "a.hand.json", R"({"schema": "settle.hand/1", "robot": "alpha"})");
  write(dir_ / "hands" / "b.hand.json", R"({"schema": "settle.hand/1", "robot": "beta"})");
  write(dir_ / "hands" / "broken.hand.json", "{ not json");
  write(dir_ / "hands" / "number.hand.json", R"({"schema": "settle.hand/1", "robot": 7})");
  write(dir_ / "hands" / "scene.json", R"({"schema": "settle.scene/1", "robot": "gamma"})");
  write(dir_ / "hands" / "other.hand.json", R"({"schema": "settle.scene/1", "robot": "delta"})");
  EXPECT_EQ(handFileFor("beta", dir_ / "hands"), dir_ / "hands" / "b.hand.json");
  EXPECT_EQ(handFileFor("alpha", dir_ / "hands"), dir_ / "hands" / "a.hand.json");
  EXPECT_TRUE(handFileFor("gamma", dir_ / "hands").empty()) << "not a .hand.json file";
  EXPECT_TRUE(handFileFor("delta", dir_ / "hands").empty()) << "not the hand schema";
  EXPECT_TRUE(handFileFor("7", dir_ / "hands").empty());
  EXPECT_TRUE(handFileFor("beta", dir_ / "nowhere").empty());
  // the project's own: the real SDH's and Robotiq's URDF robot names
  const fs::path bundled = fs::path(SETTLE_SOURCE_DIR) / "assets" / "grippers" / "hands";
  EXPECT_EQ(handFileFor("schunk_sdh", bundled).filename(), "schunk_sdh.hand.json");
  EXPECT_EQ(handFileFor("robotiq-3f-gripper_articulated", bundled).filename(), "robotiq_3f.hand.json");
}

}  // namespace
}  // namespace settle::test
