// Scene files (settle.scene/1): every key read, defaults, paths resolved against the file, and every error naming
// the file and the key.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "settle/error.h"
#include "settle/io/scene.h"
#include "test_support.h"

namespace settle {
namespace {

namespace fs = std::filesystem;

class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("scene_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "meshes");
    std::ofstream(dir_ / "meshes" / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  }
  std::string write(const std::string& text, const std::string& name = "s.json") {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  /// The message of the error loading `text` throws.
  std::string errorOf(const std::string& text) {
    try {
      loadScene(write(text));
    } catch (const Error& e) {
      return e.what();
    }
    return "(no error)";
  }
  fs::path dir_;
};

// A scene written elsewhere reads back as it was: the same mesh files (by absolute paths), poses to the last bit,
// units, up axes, gravity, and the gripper and planner objects; strings keep their brackets and spaces.
TEST_F(SceneFileTest, WrittenScenesReadBackTheSame) {
  fs::create_directories(dir_ / "odd [1] name");
  std::ofstream(dir_ / "odd [1] name" / "a b.obj")
      << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n";
  const Scene a = loadScene(write(R"({
    "schema": "settle.scene/1",
    "object": {"mesh": "odd [1] name/a b.obj", "scale": 0.01, "up": "y",
               "pose": [[0,-1,0,0.1],[1,0,0,0.2],[0,0,1,0.3],[0,0,0,1]]},
    "area": {"mesh": "meshes/tri.obj", "pose": [1,0,0,0, 0,1,0,0, 0,0,1,-0.5, 0,0,0,1]},
    "gravity": [0, 0, -9.81],
    "gripper": {"urdf": "/abs/g [2].urdf", "hand": "/abs/g.hand.json"},
    "planner": {"spacing": 0.09, "com": "volume", "balance": false}
  })"));
  Scene changed = a;
  changed.object.pose.linear() = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  changed.object.pose.translation() = Vec3(1.0 / 3, -2.0 / 7, 0.1);
  fs::create_directories(dir_ / "elsewhere");
  const std::string file = (dir_ / "elsewhere" / "w.json").string();
  writeScene(changed, file);
  const Scene b = loadScene(file);
  EXPECT_TRUE(fs::equivalent(b.object.resolved, a.object.resolved));
  EXPECT_TRUE(fs::path(b.object.path).is_absolute());
  ASSERT_TRUE(b.area.has_value());
  EXPECT_TRUE(fs::equivalent(b.area->resolved, a.area->resolved));
  EXPECT_EQ(b.object.pose.matrix(), changed.object.pose.matrix());
  EXPECT_EQ(b.area->pose.matrix(), a.area->pose.matrix());
  EXPECT_EQ(b.object.load.scale, 0.01);
  EXPECT_EQ(b.object.load.up, 'y');
  EXPECT_EQ(b.gravity, a.gravity);
  EXPECT_EQ(nlohmann::json::parse(b.gripper_json), nlohmann::json::parse(a.gripper_json));
  EXPECT_EQ(nlohmann::json::parse(b.planner_json), nlohmann::json::parse(a.planner_json));
  // people read it too: a pose's rows each on one line
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("[1.0, 0.0, 0.0, 0.0]"), std::string::npos) << text;
  EXPECT_NE(text.find("[0.0, 0.0, -1.0]"), std::string::npos) << text;
}

TEST_F(SceneFileTest, ReadsEveryKey) {
  const std::string path = write(R"({
    "schema": "settle.scene/1",
    "object": {"mesh": "meshes/tri.obj", "scale": 0.01, "up": "y",
               "pose": [[0,-1,0,0.1],[1,0,0,0.2],[0,0,1,0.3],[0,0,0,1]]},
    "area": {"mesh": "meshes/tri.obj", "pose": [1,0,0,0, 0,1,0,0, 0,0,1,-0.5, 0,0,0,1]},
    "gravity": [0, 0, -9.81],
    "gripper": {"urdf": "g.urdf"},
    "planner": {"spacing": 0.09, "depth": 4, "orientations": 6, "top": 3, "friction": 0.3, "tipping_angle": 0,
                "support": 0.002, "balance": false, "com": "surface"}
  })");
  const Scene s = loadScene(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.object.path, "meshes/tri.obj");
  EXPECT_EQ(fs::path(s.object.resolved), (dir_ / "meshes" / "tri.obj").lexically_normal());
  EXPECT_DOUBLE_EQ(s.object.load.scale, 0.01);
  EXPECT_EQ(s.object.load.up, 'y');
  test::expectNear(s.object.pose.translation(), Vec3(0.1, 0.2, 0.3), 0);
  test::expectNear(s.object.pose.linear() * Vec3::UnitX(), Vec3::UnitY(), 1e-15);  // row-major
  ASSERT_TRUE(s.area);
  EXPECT_DOUBLE_EQ(s.area->pose.translation().z(), -0.5);
  EXPECT_DOUBLE_EQ(s.area->load.scale, 1.0);
  test::expectNear(s.gravity, Vec3(0, 0, -1), 1e-15);
  EXPECT_NE(s.gripper_json.find("g.urdf"), std::string::npos);
  EXPECT_NE(s.planner_json.find("spacing"), std::string::npos);
  const ScenePlacement& p = s.placement;
  EXPECT_EQ(p.spacing, 0.09);
  EXPECT_EQ(p.depth, 4);
  EXPECT_EQ(p.orientations, 6);
  EXPECT_EQ(p.top, 3);
  EXPECT_EQ(p.friction, 0.3);
  EXPECT_EQ(p.tipping_angle, 0.0);
  EXPECT_EQ(p.support, 0.002);
  EXPECT_EQ(p.balance, false);
  EXPECT_EQ(p.com, CentreOfMass::SurfaceCentroid);
}

// The scene's planner values replace a command's defaults, but not the options given on its command line.
TEST_F(SceneFileTest, PlannerValuesGiveWayToTheCommandLine) {
  const Scene s = loadScene(write(R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"},
    "planner": {"spacing": 0.06, "orientations": 6, "com": "volume"}})"));
  PlacementParams defaults;
  defaults.depth = 7;
  const PlacementParams p = s.placement.over(defaults);
  EXPECT_EQ(p.spacing, 0.06);
  EXPECT_EQ(p.orientations, 6);
  EXPECT_EQ(p.com, CentreOfMass::VolumeCentroid);
  EXPECT_EQ(p.depth, 7);  // not set by the scene
  EXPECT_EQ(p.friction, defaults.friction);
  const PlacementParams kept = s.placement.over(defaults, {"spacing", "com"});
  EXPECT_EQ(kept.spacing, defaults.spacing);
  EXPECT_EQ(kept.com, defaults.com);
  EXPECT_EQ(kept.orientations, 6);
  // a scene without a planner object changes nothing
  const Scene bare = loadScene(write(R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}})"));
  EXPECT_EQ(bare.placement.over(defaults).spacing, defaults.spacing);
  EXPECT_EQ(bare.placement.over(defaults).orientations, defaults.orientations);
}

TEST_F(SceneFileTest, Defaults) {
  const Scene s = loadScene(write(R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}})"));
  test::expectNear(s.object.pose.matrix(), Eigen::Matrix4d::Identity(), 0);
  EXPECT_EQ(s.object.load.up, 'z');
  EXPECT_FALSE(s.area);
  test::expectNear(s.gravity, Vec3(0, 0, -1), 0);
  EXPECT_TRUE(s.gripper_json.empty());
  EXPECT_TRUE(s.planner_json.empty());
}

TEST_F(SceneFileTest, LoadsMeshesWithUnitsAndUpAxis) {
  const Scene s = loadScene(write(R"({"schema": "settle.scene/1",
    "object": {"mesh": "meshes/tri.obj", "scale": 0.01, "up": "y"}})"));
  const Mesh m = loadSceneMesh(s, s.object, "object");
  EXPECT_NEAR(m.bounds.sizes().maxCoeff(), 0.01, 1e-12);
}

struct BadScene {
  const char* text;
  const char* key;      // must appear in the message
  const char* problem;  // and this
};

TEST_F(SceneFileTest, ErrorsNameTheFileAndTheKey) {
  const BadScene cases[] = {
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "colour": 1})", "colour", "unknown key"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj", "units": "cm"}})", "object.units",
       "unknown key"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "nothere.obj"}})", "object.mesh", "does not exist"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": 3}})", "object.mesh", "expected a string"},
      {R"({"schema": "settle.scene/1", "object": {}})", "object.mesh", "missing"},
      {R"({"schema": "settle.scene/1"})", "object", "missing"},
      {R"({"schema": "settle.scene/1", "object": "meshes/tri.obj"})", "object", "expected an object"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj", "scale": "0.01"}})", "object.scale",
       "expected a number"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj", "scale": -1}})", "object.scale",
       "positive"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj", "up": "w"}})", "object.up", "expected"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj", "pose": [1, 2, 3]}})", "object.pose",
       "4x4"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj",
           "pose": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}})", "object.pose", "rigid"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj",
           "pose": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,"x",1]]}})", "object.pose[3][2]", "expected a number"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "area": {"mesh": "gone.stl"}})",
       "area.mesh", "does not exist"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "gravity": [0, 0]})", "gravity",
       "3 numbers"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "gravity": [0, 0, 0]})", "gravity",
       "zero"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "gripper": 5})", "gripper",
       "expected an object"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"spaceing": 1}})",
       "planner.spaceing", "unknown key"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"spacing": -1}})",
       "planner.spacing", "positive"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"depth": 2.5}})",
       "planner.depth", "whole number"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"top": 0}})",
       "planner.top", "at least 1"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"balance": 1}})",
       "planner.balance", "true or false"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"com": "middle"}})",
       "planner.com", "vertex"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"}, "planner": {"friction": "lots"}})",
       "planner.friction", "expected a number"},
      {R"({"object": {"mesh": "meshes/tri.obj"}})", "schema", "missing"},
      {R"({"schema": "settle.result/1", "object": {"mesh": "meshes/tri.obj"}})", "schema", "expected"},
      {R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/tri.obj"})", "malformed JSON", "line"},
      {R"([1, 2])", "(top level)", "expected a JSON object"},
  };
  for (const BadScene& c : cases) {
    const std::string msg = errorOf(c.text);
    EXPECT_NE(msg.find("s.json"), std::string::npos) << c.text << " -> " << msg;
    EXPECT_NE(msg.find(c.key), std::string::npos) << c.text << " -> " << msg;
    EXPECT_NE(msg.find(c.problem), std::string::npos) << c.text << " -> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST_F(SceneFileTest, MissingSceneFile) {
  try {
    loadScene((dir_ / "absent.json").string());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json"), std::string::npos);
  }
}

TEST_F(SceneFileTest, UnreadableMeshNamesSceneAndKey) {
  std::ofstream(dir_ / "meshes" / "junk.obj") << "this is not a mesh\n";
  const Scene s = loadScene(write(R"({"schema": "settle.scene/1", "object": {"mesh": "meshes/junk.obj"}})"));
  try {
    loadSceneMesh(s, s.object, "object");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: object.mesh"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace settle
