// settle.grasps/1: a round trip compares equal field by field, files written before `weight`, `weak`, `turns` and
// `passes` still read, and bad files name the file and the key.

#include "settle/io/grasps_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "settle/error.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

GraspResult someGrasps() {
  GraspResult r;
  r.backend = "cpu";
  r.device = "2 cores";
  r.object = "objects/mug.obj";
  r.gripper = "settle_hand";
  r.hand = "hands/settle_hand.hand.json";
  r.candidates = 120;
  r.base_reached = 80;
  r.force_closure = 12;
  r.weak = 3;
  r.behind = 2;
  r.turns = 4;
  r.passes = 3;
  r.timing.total_ms = 1234.5;
  r.timing.rotations_ms = 1000.25;
  r.timing.nodes = 999;
  r.timing.rotations = 4321;
  for (int i = 0; i < 2; ++i) {
    Grasp g;
    g.rank = i;
    g.quality.epsilon = 0.05 / (i + 1);
    g.quality.volume = 1e-3 * (i + 1);
    g.quality.weight = 0.2 / (i + 1) + 1.0 / 3.0;
    g.quality.score = 0.07 - 0.01 * i;
    g.quality.force_closure = true;
    g.candidate = 17 + i;
    g.approach_patch = 5 + i;
    g.preset = i ? "parallel" : "spherical";
    g.trace_node = 40 * i;
    g.base_pose = Pose::Identity();
    g.base_pose.linear() = Eigen::AngleAxisd(0.3 + i, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    g.base_pose.translation() = Vec3(0.01, -0.02, 0.3 * i);
    g.joints = {{"finger_1_proximal_joint", 0.25 * i}, {"finger_1_knuckle_joint", 1.0 / 7.0}};
    g.contacts = {{Vec3(0.1, 0.2, 0.3), Vec3(0, 0, 1), "finger_1_distal"}, {Vec3(0, 0, 0), Vec3(1, 0, 0), "palm"}};
    r.grasps.push_back(g);
  }
  return r;
}

class GraspsIoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::freshTempDir("grasps_io_test"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(GraspsIoTest, RoundTrip) {
  const GraspResult a = someGrasps();
  writeGrasps(a, path("g.json"));
  const GraspResult b = readGrasps(path("g.json"));
  EXPECT_EQ(b.object, a.object);
  EXPECT_EQ(b.gripper, a.gripper);
  EXPECT_EQ(b.hand, a.hand);
  EXPECT_FALSE(toJson(GraspResult{}).contains("hand")) << "a file without a hand names none";
  EXPECT_EQ(b.force_closure, a.force_closure);
  EXPECT_EQ(b.weak, a.weak);
  EXPECT_EQ(b.behind, a.behind);
  EXPECT_EQ(b.turns, a.turns);
  EXPECT_EQ(b.passes, a.passes);
  EXPECT_EQ(b.timing.total_ms, a.timing.total_ms);
  EXPECT_EQ(b.timing.rotations, a.timing.rotations);
  ASSERT_EQ(b.grasps.size(), a.grasps.size());
  for (size_t i = 0; i < a.grasps.size(); ++i) {
    const Grasp &x = a.grasps[i], &y = b.grasps[i];
    EXPECT_EQ(y.rank, x.rank);
    EXPECT_EQ(y.quality.epsilon, x.quality.epsilon);
    EXPECT_EQ(y.quality.volume, x.quality.volume);
    EXPECT_EQ(y.quality.weight, x.quality.weight);
    EXPECT_EQ(y.quality.score, x.quality.score);
    EXPECT_EQ(y.quality.force_closure, x.quality.force_closure);
    EXPECT_EQ(y.candidate, x.candidate);
    EXPECT_EQ(y.approach_patch, x.approach_patch);
    EXPECT_EQ(y.preset, x.preset);
    EXPECT_EQ(y.trace_node, x.trace_node);
    EXPECT_TRUE(y.base_pose.isApprox(x.base_pose, 0)) << "grasp " << i;
    EXPECT_EQ(y.joints, x.joints);
    ASSERT_EQ(y.contacts.size(), x.contacts.size());
    for (size_t c = 0; c < x.contacts.size(); ++c) {
      EXPECT_EQ(y.contacts[c].point, x.contacts[c].point);
      EXPECT_EQ(y.contacts[c].normal, x.contacts[c].normal);
      EXPECT_EQ(y.contacts[c].link, x.contacts[c].link);
    }
  }
}

TEST_F(GraspsIoTest, FilesWithoutWeightReadWithDefaults) {
  json j = toJson(someGrasps());
  j.erase("weak");
  j.erase("behind");
  j.erase("turns");
  j.erase("passes");
  for (json& g : j["grasps"]) g["quality"].erase("weight");
  const GraspResult r = graspsFromJson(j, "old.json");
  EXPECT_EQ(r.weak, 0);
  EXPECT_EQ(r.behind, 0);
  EXPECT_EQ(r.turns, 1);
  EXPECT_EQ(r.passes, 1);
  ASSERT_EQ(r.grasps.size(), 2u);
  EXPECT_EQ(r.grasps[0].quality.weight, 0.0);
  EXPECT_EQ(r.grasps[1].quality.epsilon, someGrasps().grasps[1].quality.epsilon);
}

TEST_F(GraspsIoTest, BadFilesNameFileAndKey) {
  auto expectError = [](void (*edit)(json&), const std::string& key) {
    json j = toJson(someGrasps());
    edit(j);
    try {
      graspsFromJson(j, "g.json");
      FAIL() << "no error for " << key;
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("g.json"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
    }
  };
  expectError([](json& j) { j["grasps"][1]["quality"]["weight"] = "heavy"; }, "grasps[1].quality.weight");
  expectError([](json& j) { j["weak"] = 1.5; }, "weak");
  expectError([](json& j) { j["turns"] = "four"; }, "turns");
  expectError([](json& j) { j["grasps"][0].erase("base_pose"); }, "grasps[0]");
  expectError([](json& j) { j["schema"] = "settle.grasps/0"; }, "schema");
}

TEST_F(GraspsIoTest, NonFiniteWeightIsNotWritten) {
  GraspResult r = someGrasps();
  r.grasps[1].quality.weight = std::numeric_limits<double>::infinity();
  EXPECT_THROW(writeGrasps(r, path("bad.json")), Error);
  EXPECT_FALSE(fs::exists(path("bad.json")));
}

}  // namespace
}  // namespace settle
